/** `quatlab convert`: rotations from one representation to another, JSON array in, JSON array out. */
import {
  InputError,
  matrixToQuat,
  matrixToEuler,
  quatToMatrix,
  toAxisAngle,
  parseAxisAngleEntry,
  parseEulerAngles,
  parseJsonText,
  parseQuatEntry,
  readNumbers,
  isEulerOrder,
  EULER_ORDERS,
  type EulerOrder,
  type Mat3,
  type Quat,
} from '../lib/internals.ts';
import { formatJson, MAX_INPUT_BYTES, parseOptions, readInputText, requireOption, type CliIO, type Command } from './args.ts';

/** A representation named by `--from` / `--to`. */
type Repr = { kind: 'quat' } | { kind: 'axis-angle' } | { kind: 'matrix' } | { kind: 'euler'; order: EulerOrder };

function parseRepr(s: string, option: string): Repr {
  if (s === 'quat' || s === 'axis-angle' || s === 'matrix') return { kind: s };
  if (s.startsWith('euler:')) {
    const order = s.slice('euler:'.length);
    if (!isEulerOrder(order)) {
      throw new InputError(`convert: --${option} ${s}: unknown Euler order "${order}" (one of ${EULER_ORDERS.join(', ')})`);
    }
    return { kind: 'euler', order };
  }
  throw new InputError(`convert: --${option} ${s}: unknown representation (quat, axis-angle, matrix or euler:ORDER)`);
}

function readMatrix(v: unknown, what: string): Mat3 {
  if (!Array.isArray(v) || v.length !== 3) {
    throw new InputError(`${what} must be a 3×3 matrix as nested rows [[r00, r01, r02], …]`);
  }
  const rows = v.map((row, i) => readNumbers(row, 3, `${what}[${i}]`));
  return rows.map((r) => [r[0], r[1], r[2]]) as unknown as Mat3;
}

interface ConvertOptions {
  readonly orthonormalize: boolean;
}

/** Decodes one input item to a unit quaternion; errors name `what` (the item). */
function decode(item: unknown, from: Repr, what: string, opts: ConvertOptions): Quat {
  switch (from.kind) {
    case 'quat':
      return parseQuatEntry(item, what);
    case 'axis-angle':
      return parseAxisAngleEntry(item, what);
    case 'euler':
      return parseEulerAngles(item, from.order, what);
    case 'matrix':
      try {
        return matrixToQuat(readMatrix(item, what), { orthonormalize: opts.orthonormalize });
      } catch (err) {
        if (err instanceof InputError && !err.message.startsWith(what)) throw new InputError(`${what}: ${err.message}`);
        throw err;
      }
  }
}

/** Encodes a unit quaternion in the output representation. */
function encode(q: Quat, to: Repr): unknown {
  switch (to.kind) {
    case 'quat':
      return q;
    case 'axis-angle': {
      const { axis, angle } = toAxisAngle(q);
      return { angle, axis };
    }
    case 'matrix':
      return quatToMatrix(q);
    case 'euler':
      return matrixToEuler(quatToMatrix(q), to.order);
  }
}

/**
 * Converts every item of the JSON array `text`: returns the output JSON, one item per line.
 * Any bad item is an InputError naming its index, and nothing is returned.
 */
export function convertText(text: string, from: Repr, to: Repr, source: string, opts: ConvertOptions): string {
  const data = parseJsonText(text, source);
  if (!Array.isArray(data)) throw new InputError(`${source}: the input must be a JSON array, one item per rotation`);
  const lines = data.map((item, i) => formatJson(encode(decode(item, from, `item ${i}`, opts), to)));
  return lines.length === 0 ? '[]\n' : `[\n  ${lines.join(',\n  ')}\n]\n`;
}

const USAGE = `usage: quatlab convert --from R --to R [--in FILE|-] [--orthonormalize]

Converts a JSON array of rotations (read from FILE, or stdin for - or no --in) and prints a JSON array.
R is one of
  quat          [w, x, y, z] (input also { "w", "x", "y", "z" }); normalized; output keeps the sign,
                except that a matrix input gives w >= 0
  axis-angle    { "angle": a, "axis": [x, y, z] }; output: unit axis, angle in [0, pi]
  matrix        3x3 rotation as nested rows [[r00, r01, r02], ...]; input must be a rotation to 1e-6
                unless --orthonormalize (nearest rotation) is given
  euler:ORDER   [a1, a2, a3] in radians; ORDER is xyz, xzy, yxz, yzx, zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz
                (lower case extrinsic: xyz is R = Rz(a3) Ry(a2) Rx(a1)) or the same in upper case (intrinsic)
The input is at most ${MAX_INPUT_BYTES} bytes (64 MiB). Exit code 2 and one line on stderr naming the item for bad input.
`;

/** The `convert` command. */
export const convert: Command = {
  summary: 'convert rotations between quat, axis-angle, matrix and euler:ORDER',
  usage: USAGE,
  async run(argv: readonly string[], io: CliIO): Promise<number> {
    if (argv.includes('--help') || argv.includes('-h')) {
      io.stdout(USAGE);
      return 0;
    }
    const opts = parseOptions(argv, { from: 'value', to: 'value', in: 'value', orthonormalize: 'flag' }, 'convert');
    const from = parseRepr(requireOption(opts, 'from', 'convert'), 'from');
    const to = parseRepr(requireOption(opts, 'to', 'convert'), 'to');
    if (opts.orthonormalize && from.kind !== 'matrix') {
      throw new InputError('convert: --orthonormalize applies only to --from matrix');
    }
    const { text, source } = await readInputText(opts, io);
    io.stdout(convertText(text, from, to, source, { orthonormalize: opts.orthonormalize === true }));
    return 0;
  },
};
