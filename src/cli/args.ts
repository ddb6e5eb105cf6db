/** What every command of the command line shares: its IO, option parsing, input reading and exit codes. */
import { InputError } from '../lib/index.ts';

/** The world a command sees; the real one is in main.ts, tests pass their own. */
export interface CliIO {
  readStdin(): Promise<string>;
  readFile(path: string): Promise<string>;
  stdout(s: string): void;
  stderr(s: string): void;
}

/** A subcommand: `run` gets the arguments after its name and returns the exit code. */
export interface Command {
  /** One line for the command list of `--help`. */
  readonly summary: string;
  /** The full usage text printed by `quatlab <command> --help`. */
  readonly usage: string;
  run(argv: readonly string[], io: CliIO): Promise<number>;
}

/** Option kinds: `value` takes the next argument (or `--name=value`), `flag` takes none. */
export type OptionSpec = Readonly<Record<string, 'value' | 'flag'>>;

/** Parsed options: a string for each value option given, `true` for each flag given. */
export type Options = Record<string, string | true>;

/**
 * Parses `--name value`, `--name=value` and `--flag` against `spec`. An unknown option, an option given
 * twice, a value option without a value, a value for a flag, or a bare argument is an InputError.
 * A value may itself start with "-" (e.g. `--in -`), but not with "--".
 */
export function parseOptions(argv: readonly string[], spec: OptionSpec, command: string): Options {
  const out: Options = {};
  const known = Object.keys(spec).map((k) => `--${k}`).join(', ');
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (!arg.startsWith('--') || arg === '--') {
      throw new InputError(`${command}: unexpected argument "${arg}" (options: ${known})`);
    }
    const eq = arg.indexOf('=');
    const name = arg.slice(2, eq < 0 ? undefined : eq);
    const kind = Object.hasOwn(spec, name) ? spec[name] : undefined;
    if (kind === undefined) throw new InputError(`${command}: unknown option --${name} (options: ${known})`);
    if (Object.hasOwn(out, name)) throw new InputError(`${command}: option --${name} is given more than once`);
    if (kind === 'flag') {
      if (eq >= 0) throw new InputError(`${command}: option --${name} takes no value`);
      out[name] = true;
      continue;
    }
    let value: string | undefined;
    if (eq >= 0) value = arg.slice(eq + 1);
    else if (i + 1 < argv.length && !argv[i + 1].startsWith('--')) value = argv[++i];
    if (value === undefined || value === '') throw new InputError(`${command}: option --${name} needs a value`);
    out[name] = value;
  }
  return out;
}

/** The value of the value option `name`, or an InputError saying it is required. */
export function requireOption(opts: Options, name: string, command: string): string {
  const v = opts[name];
  if (typeof v !== 'string') throw new InputError(`${command}: option --${name} is required`);
  return v;
}

/**
 * The largest input file or stdin the command line reads (64 MiB): about 700,000 key frames as
 * `{ "w", "x", "y", "z" }` objects, more than any accepted frame count can hold, and far below V8's
 * string limit (about 512 MiB), so a larger input is bad input rather than an engine failure.
 */
export const MAX_INPUT_BYTES = 64 * 1024 * 1024;

/** The InputError for an input of more than MAX_INPUT_BYTES. */
export function inputTooLarge(source: string): InputError {
  return new InputError(`${source} is larger than the input cap of ${MAX_INPUT_BYTES} bytes (64 MiB)`);
}

/**
 * The text named by the option `name` (default `in`): a file path, or `-` or no option for stdin.
 * A file that cannot be read is an InputError naming it. A UTF-8 byte-order mark at the start (which
 * some editors write) is dropped, since JSON.parse rejects it.
 */
export async function readInputText(opts: Options, io: CliIO, name = 'in'): Promise<{ text: string; source: string }> {
  const path = opts[name];
  let text: string;
  let source: string;
  if (path === undefined || path === '-') {
    text = await io.readStdin();
    source = 'stdin';
  } else if (path === true) {
    throw new InputError(`option --${name} needs a file name or -`);
  } else {
    try {
      text = await io.readFile(path);
    } catch (err) {
      if (err instanceof InputError) throw err;
      const code = (err as { code?: unknown }).code;
      throw new InputError(`cannot read ${path}${typeof code === 'string' ? ` (${code})` : ''}`);
    }
    source = path;
  }
  if (text.length > MAX_INPUT_BYTES) throw inputTooLarge(source);
  return { text: text.charCodeAt(0) === 0xfeff ? text.slice(1) : text, source };
}

/** Exit code for an error: 2 for bad input (InputError, RangeError), 1 for anything else (a failure). */
export function exitCodeFor(err: unknown): number {
  return err instanceof InputError || err instanceof RangeError ? 2 : 1;
}

/** Writes the one-line `quatlab: <message>` for err to stderr and returns its exit code. */
export function reportError(err: unknown, io: CliIO): number {
  const msg = err instanceof Error ? err.message : String(err);
  io.stderr(`quatlab: ${msg.replace(/\s*\n\s*/g, ' ')}\n`);
  return exitCodeFor(err);
}

/** JSON for numbers at full precision (the shortest string that reads back as the same double), −0 as 0. */
export function formatJson(value: unknown): string {
  return JSON.stringify(value, (_k, v: unknown) => (Object.is(v, -0) ? 0 : v));
}
