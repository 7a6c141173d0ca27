"""Output paths of the CLI subcommands: files and directories checked before any computing."""
from __future__ import annotations

import os
import pathlib

from stsbook.cli.arguments import UsageError

def _name_max(directory):
    try:
        return os.pathconf(directory, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def check_output_file(text, suffixes, flag="--out"):
    """Check, before any computing, that ``text`` can become an output file.

    The rule for every command: the parent directory must exist (an error names it if it does
    not) and accept a new file (tried with a temporary file, which is removed); the target must
    not be a directory; the suffix picks the format. Files are then written atomically
    (:mod:`stsbook.files`).

    Parameters
    ----------
    text : str
        The path as typed after the flag.
    suffixes : sequence of str
        Accepted suffixes, lower case with the dot (e.g. ``(".npz", ".csv")``).
    flag : str
        The flag named in error messages.

    Returns
    -------
    pathlib.Path
        The output path.

    Raises
    ------
    UsageError
        One line naming ``flag``: a directory, a wrong suffix, a missing or read-only directory,
        a file name longer than the file system allows.
    """
    path = pathlib.Path(text)
    kinds = ", ".join(suffixes)
    try:
        if not text or text.endswith(os.sep) or path.is_dir():
            raise UsageError(f"{flag} {text!r} is a directory; give a file name ending in {kinds}")
    except OSError:
        pass                                    # e.g. name too long: reported below
    if path.suffix.lower() not in suffixes:
        raise UsageError(f"{flag} must name a file ending in {kinds} (got {text!r})")
    parent = _check_parent(path, flag)
    limit = _name_max(parent)
    if len(os.fsencode(path.name)) > limit:
        raise UsageError(f"{flag} file name is too long ({len(os.fsencode(path.name))} bytes; at most {limit})")
    return path


def check_output_dir(text, flag="--out"):
    """Check an output directory: it may be created, but its parent must exist and accept files.

    Parameters
    ----------
    text : str
        The directory as typed after the flag.
    flag : str
        The flag named in error messages.

    Returns
    -------
    pathlib.Path
        The directory (not yet created if it does not exist).

    Raises
    ------
    UsageError
        One line naming ``flag``: an existing non-directory, a missing or read-only parent.
    """
    path = pathlib.Path(text)
    if path.exists() and not path.is_dir():
        raise UsageError(f"{flag} {text!r} exists and is not a directory")
    if path.is_dir():
        _try_write(path, flag)
        return path
    _check_parent(path, flag)
    return path


def _check_parent(path, flag):
    parent = path.parent if str(path.parent) else pathlib.Path(".")
    if not parent.exists():
        missing = parent
        while not missing.parent.exists() and missing.parent != missing:
            missing = missing.parent
        raise UsageError(f"{flag}: directory {str(missing)!r} does not exist (create it first)")
    if not parent.is_dir():
        raise UsageError(f"{flag}: {str(parent)!r} is not a directory")
    _try_write(parent, flag)
    return parent


def _try_write(directory, flag):
    """Create and remove a temporary file in ``directory`` (the only test that root, read-only
    file systems and /proc answer truthfully)."""
    import tempfile

    try:
        fd, tmp = tempfile.mkstemp(dir=directory, prefix=".stsbook-check-")
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise UsageError(f"{flag}: cannot write in directory {str(directory)!r} ({exc.strerror})") from None


def output_file(*suffixes, flag="--out"):
    """argparse type for an output file with one of ``suffixes``, checked at parse time.

    Parameters
    ----------
    *suffixes : str
        Accepted suffixes with the dot, e.g. ``".csv", ".png"``.
    flag : str
        The flag the errors name.

    Returns
    -------
    callable
        ``convert(text) -> pathlib.Path`` (:func:`check_output_file`); raises
        ``argparse.ArgumentTypeError`` for a path that cannot be written.
    """
    import argparse

    def convert(text):
        try:
            return check_output_file(text, suffixes, flag)
        except UsageError as exc:
            raise argparse.ArgumentTypeError(_strip_flag(str(exc), flag)) from None
    return convert


def output_dir(flag="--out"):
    """argparse type for an output directory, checked at parse time and created when written.

    Parameters
    ----------
    flag : str
        The flag the errors name.

    Returns
    -------
    callable
        ``convert(text) -> pathlib.Path`` (:func:`check_output_dir`); raises
        ``argparse.ArgumentTypeError`` for a directory that cannot be written.
    """
    import argparse

    def convert(text):
        try:
            return check_output_dir(text, flag)
        except UsageError as exc:
            raise argparse.ArgumentTypeError(_strip_flag(str(exc), flag)) from None
    return convert


def _strip_flag(message, flag):
    """argparse prefixes 'argument --out: '; drop the flag from the message's start."""
    for prefix in (f"{flag}: ", f"{flag} "):
        if message.startswith(prefix):
            return message[len(prefix):]
    return message
