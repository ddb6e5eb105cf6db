/**
 * The one error class the library throws for bad input: a wrong length, a non-finite or non-numeric
 * entry, a zero quaternion where a rotation is meant, an unknown name. Its message says what is wrong
 * and where. The CLI maps it to exit code 2. It extends RangeError, the class the library threw for
 * some of these before, so that `catch (e) { if (e instanceof RangeError) … }` keeps working.
 */
export class InputError extends RangeError {
  override name = 'InputError';
}
