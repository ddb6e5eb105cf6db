/** The error the library throws for bad input from a person or a file (the CLI maps it to exit code 2). */
export class InputError extends Error {
  override name = 'InputError';
}
