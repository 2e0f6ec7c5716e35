"""grangas.run holds the run's allocator setting (run/allocator.hpp) in the interpreter.

Every run maps blocks of 1 MiB and more on their own, so that memory freed between phases
leaves the process; without it glibc raises its mmap threshold to the size of the largest block
freed, the next large blocks come from the heap, and a whole run at N = 477,500 peaks ~25 %
higher (docs/performance.md; Cli.ARunsPeakMemoryGrowsWithNoMoreThanTheModelSays measures the
CLI's peak). Checked in fresh interpreters (a block once in the heap stays there): without a run
glibc's dynamic threshold puts a 24 MiB block in the heap after a 30 MiB one was freed (so the
check can fail); after grangas.run the 24 MiB block is mapped on its own.
"""
import os
import platform
import subprocess
import sys
import textwrap

import pytest

from conftest import TINY

CHECK = textwrap.dedent("""
    import ctypes, sys
    import grangas

    class Mallinfo2(ctypes.Structure):
        _fields_ = [(n, ctypes.c_size_t) for n in ("arena", "ordblks", "smblks", "hblks",
                    "hblkhd", "usmblks", "fsmblks", "uordblks", "fordblks", "keepcost")]

    libc = ctypes.CDLL(None)
    libc.mallinfo2.restype = Mallinfo2
    libc.malloc.restype = ctypes.c_void_p
    libc.malloc.argtypes = [ctypes.c_size_t]
    libc.free.argtypes = [ctypes.c_void_p]

    def mapped_after_a_larger_block_was_freed():
        # 30 MiB: below glibc's cap on the dynamic threshold (32 MiB), which it raises to this;
        # 24 MiB: more than the heap has free (it is mapped only when the heap cannot serve it).
        libc.free(libc.malloc(30 << 20))
        before = libc.mallinfo2().hblks
        p = libc.malloc(24 << 20)
        mapped = libc.mallinfo2().hblks > before
        libc.free(p)
        return mapped

    if len(sys.argv) > 1:
        grangas.run(eval(sys.argv[1]), out=sys.argv[2], progress=False)
    print(mapped_after_a_larger_block_was_freed())
""")


def mapped(*args):
    p = subprocess.run([sys.executable, "-c", CHECK, *args], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout.split()


@pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="the setting is glibc's")
@pytest.mark.skipif("asan" in os.environ.get("LD_PRELOAD", ""),
                    reason="AddressSanitizer's allocator replaces glibc's")
def test_grangas_run_maps_large_blocks_on_their_own(tmp_path):
    assert mapped() == ["False"]  # glibc's default, with grangas imported
    assert mapped(repr(TINY), str(tmp_path / "run")) == ["True"]
