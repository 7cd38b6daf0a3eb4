"""A one-line progress bar redrawn in place on a terminal (scripts/fuzz):
cases done of the budget (or time used of --time), bad runs so far, time
left; nothing at all when its file descriptor is not a terminal."""
import os
import time

WIDTH = 24


def _clock(s):
    s = int(s + 0.5)
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60) if s >= 3600 else "%d:%02d" % (s // 60, s % 60)


class Bar:
    def __init__(self, fd=2, total=None, seconds=None):
        self.fd = fd if fd is not None and fd >= 0 and os.isatty(fd) else None
        self.total, self.seconds = total, seconds
        self.t0 = time.monotonic()
        self.shown = False

    def show(self, done, bad, what=""):
        if self.fd is None:
            return
        el = time.monotonic() - self.t0
        if self.seconds:
            f, left = min(el / self.seconds, 1.0), max(self.seconds - el, 0)
            count = "%d cases" % done
        else:
            f = done / self.total if self.total else 1.0
            left = el / done * (self.total - done) if done else None
            count = "%d/%d cases" % (done, self.total)
        k = int(f * WIDTH)
        text = "\r\033[K[%s%s] %s, %d bad, %s%s  %s" % (
            "#" * k, "." * (WIDTH - k), count, bad, _clock(el),
            ", ~%s left" % _clock(left) if left is not None and done else "", what[:60])
        os.write(self.fd, text.encode())
        self.shown = True

    def clear(self):
        """Before a line goes to the same terminal."""
        if self.fd is not None and self.shown:
            os.write(self.fd, b"\r\033[K")
            self.shown = False
