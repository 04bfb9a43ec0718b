#!/usr/bin/env python3
"""The file rules of vsing's C++ side (src/vsing/io/input_file.h, atomic_file.h) for the analysis scripts.

usage: vsing_files.py check FILE...   (exit 0 when every FILE is a regular file vsing would read, else 1
                                        with one line naming the first that is not)

Inputs: only regular files are read. A FIFO would block the report for ever, a device never ends, a
directory is no file; open_input() opens without blocking, checks what it opened, and only then reads.
Outputs: written to a temporary ".vsing-tmp-<name>-<pid>-<16 hex digits>" beside the target (the names
vsing's stale-temporary cleanup knows) and renamed into place, so a file appears whole or not at all; a
symbolic link, directory, FIFO or device at an output's name is refused, never replaced or written
through (savefig() would follow a link to wherever it points).
Errors are InputError: one line naming the file; the figure server reports them without a traceback.
"""
import os
import secrets
import stat
import sys

NAME_MAX = 255


class InputError(Exception):
    """A file of the output directory is not what vsing writes: the message names it (one line)."""


_KINDS = [(stat.S_ISDIR, "is a directory"), (stat.S_ISFIFO, "is a FIFO (named pipe)"), (stat.S_ISCHR, "is a character device"),
          (stat.S_ISBLK, "is a block device"), (stat.S_ISSOCK, "is a socket"), (stat.S_ISLNK, "is a symbolic link")]


def _kind(mode):
    for test, text in _KINDS:
        if test(mode):
            return text
    return "is not a regular file"


# The last input opened: a failure while its contents are used is reported as that file's.
last_input = None


def open_input(path, mode="r", **kw):
    """open(path, mode) for reading, refusing anything but a regular file without blocking on a FIFO."""
    global last_input
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as e:
        raise InputError("%s: cannot read it (%s)" % (path, e.strerror)) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise InputError("%s: %s, expected a regular file" % (path, _kind(st.st_mode)))
        os.set_blocking(fd, True)
        f = os.fdopen(fd, mode, **kw)
    except BaseException:
        os.close(fd)
        raise
    last_input = path
    return f


def check_input(path):
    """Raises InputError unless path is a regular file (links followed); returns its size."""
    with open_input(path, "rb") as f:
        return os.fstat(f.fileno()).st_size


def check_output(path):
    """Raises InputError unless path is absent or a regular file (a link is refused, not followed)."""
    name = os.path.basename(path)
    if len(os.fsencode(name)) > NAME_MAX:
        raise InputError("%s: the name has %d bytes, expected at most %d (NAME_MAX)" % (path, len(os.fsencode(name)), NAME_MAX))
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    if not stat.S_ISREG(st.st_mode):
        raise InputError("%s: the output path %s, expected a regular file or a new name (vsing replaces only regular files)"
                         % (path, _kind(st.st_mode)))


def temporary_for(path):
    """The temporary beside path that an atomic write uses (the C++ temporary_path_for's form)."""
    d, name = os.path.split(path)
    suffix = "-%d-%s" % (os.getpid(), secrets.token_hex(8))
    room = NAME_MAX - len(".vsing-tmp-") - len(suffix)
    b = os.fsencode(name)[:room]
    return os.path.join(d, ".vsing-tmp-" + os.fsdecode(b) + suffix)


def _commit(tmp, path):
    try:
        check_output(path)  # something may have appeared there meanwhile
        os.replace(tmp, path)
    except BaseException:
        try:
            os.remove(tmp)
        except OSError:
            pass
        raise


def write_atomic(path, data):
    """Writes str (UTF-8) or bytes to path through a temporary, after check_output(path)."""
    check_output(path)
    tmp = temporary_for(path)
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o644)
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode("utf-8") if isinstance(data, str) else data)
    except BaseException:
        if os.path.lexists(tmp):
            os.remove(tmp)
        raise
    _commit(tmp, path)


def save_figure(fig, path, **kw):
    """fig.savefig(path, **kw) through a temporary, after check_output(path): never through a link."""
    check_output(path)
    tmp = temporary_for(path)
    kw.setdefault("format", os.path.splitext(path)[1][1:] or "png")
    try:
        fig.savefig(tmp, **kw)
    except BaseException:
        if os.path.lexists(tmp):
            os.remove(tmp)
        raise
    _commit(tmp, path)


def remove_output(path):
    """Removes a stale output; refuses (InputError) anything but a regular file. False when absent."""
    check_output(path)
    try:
        os.remove(path)
        return True
    except FileNotFoundError:
        return False


def main(argv):
    if len(argv) < 2 or argv[0] != "check":
        sys.stderr.write(__doc__)
        return 2
    for p in argv[1:]:
        try:
            check_input(p)
        except InputError as e:
            sys.stderr.write("vsing_files.py: %s\n" % e)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
