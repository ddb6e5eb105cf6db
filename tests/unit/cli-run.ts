/** Runs the CLI in-process for the CLI tests: what it exits with and what it writes. */
import { runCli, type CliIO } from '../../src/cli/main.ts';

export interface Run {
  code: number;
  stdout: string;
  stderr: string;
}

/** Runs the CLI with `stdin` as standard input and `files` as the file system (any other path: ENOENT). */
export async function cli(argv: string[], stdin = '', files: Record<string, string> = {}): Promise<Run> {
  let stdout = '';
  let stderr = '';
  const io: CliIO = {
    readStdin: async () => stdin,
    readFile: async (p) => {
      if (!Object.hasOwn(files, p)) throw Object.assign(new Error(`ENOENT: ${p}`), { code: 'ENOENT' });
      return files[p]!;
    },
    stdout: (s) => void (stdout += s),
    stderr: (s) => void (stderr += s),
  };
  const code = await runCli(argv, io);
  return { code, stdout, stderr };
}
