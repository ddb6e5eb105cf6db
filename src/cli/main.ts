/** The quatlab command line: dispatches `quatlab <command> [options]` to the commands registered below. */
import { open } from 'node:fs/promises';
import { pathToFileURL } from 'node:url';
import { inputTooLarge, MAX_INPUT_BYTES, reportError, type CliIO, type Command } from './args.ts';
import { convert } from './convert.ts';
import { interpolate } from './interpolate.ts';

export type { CliIO, Command } from './args.ts';

/**
 * Every command, by name. To add one, write `src/cli/<name>.ts` exporting a `Command`, import it
 * above, and add one line here.
 */
const commands: Record<string, Command> = {
  convert,
  interpolate,
};

function usage(): string {
  const width = Math.max(...Object.keys(commands).map((n) => n.length));
  const list = Object.entries(commands)
    .map(([name, c]) => `  ${name.padEnd(width)}  ${c.summary}`)
    .join('\n');
  return `usage: npm run --silent cli -- <command> [options]\n\ncommands:\n${list}\n\n` +
    `Run a command with --help for its options. Exit codes: 0 success, 2 bad input, 1 failure.\n`;
}

/**
 * Runs the command line on `argv` (the arguments after the program name) and returns the exit code.
 * stdout is buffered and written only when the command succeeds, so a failing command prints nothing
 * there; its error goes to stderr as one line `quatlab: <message>`.
 */
export async function runCli(argv: string[], io: CliIO): Promise<number> {
  const [name, ...rest] = argv;
  if (name === undefined || name === '--help' || name === '-h' || name === 'help') {
    io.stdout(usage());
    return 0;
  }
  const command = Object.hasOwn(commands, name) ? commands[name] : undefined;
  if (command === undefined) {
    io.stderr(`quatlab: unknown command "${name}" (commands: ${Object.keys(commands).join(', ')}; see --help)\n`);
    return 2;
  }
  const out: string[] = [];
  const buffered: CliIO = { ...io, stdout: (s) => void out.push(s) };
  try {
    const code = await command.run(rest, buffered);
    if (code === 0) io.stdout(out.join(''));
    return code;
  } catch (err) {
    return reportError(err, io);
  }
}

/** The real process IO. Both readers stop with an InputError past MAX_INPUT_BYTES, before holding more. */
export const nodeIO: CliIO = {
  async readStdin() {
    const chunks: Buffer[] = [];
    let size = 0;
    for await (const chunk of process.stdin) {
      size += (chunk as Buffer).length;
      if (size > MAX_INPUT_BYTES) throw inputTooLarge('stdin');
      chunks.push(chunk as Buffer);
    }
    return Buffer.concat(chunks).toString('utf8');
  },
  async readFile(path) {
    const file = await open(path, 'r');
    try {
      if ((await file.stat()).size > MAX_INPUT_BYTES) throw inputTooLarge(path);
      return await file.readFile('utf8');
    } finally {
      await file.close();
    }
  },
  stdout: (s) => void process.stdout.write(s),
  stderr: (s) => void process.stderr.write(s),
};

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = await runCli(process.argv.slice(2), nodeIO);
}
