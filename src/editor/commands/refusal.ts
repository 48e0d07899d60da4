// A command builder throws a Refusal (before editing anything) when its
// arguments are invalid; the editor turns it into a `notice` for the user.

export class Refusal extends Error {
  override name = 'Refusal';
}

export function refuse(message: string): never {
  throw new Refusal(message);
}
