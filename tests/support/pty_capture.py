"""Run a program with its stderr on a pseudo-terminal and return what it wrote there (for the
tools' progress lines, which appear only on a terminal)."""
import os
import pty
import subprocess


def stderr_on_tty(args, timeout):
    """Run args (stdout discarded, stderr on a pty); return (exit status, stderr text)."""
    master, slave = pty.openpty()
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 4096)
        except OSError:  # EIO once the child has closed the terminal
            break
        if not data:
            break
        chunks.append(data)
    proc.wait(timeout=timeout)
    os.close(master)
    return proc.returncode, b"".join(chunks).decode("utf-8", "replace")
