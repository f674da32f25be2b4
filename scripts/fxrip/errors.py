"""The one error type the command line turns into a message and exit code 2."""


class InputError(Exception):
    """Bad input from the user: a missing or unreadable file, a malformed option, an image without the
    outline asked for. The message names the file or option."""
