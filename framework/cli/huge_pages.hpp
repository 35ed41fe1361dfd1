#pragma once
// Large arrays on transparent huge pages. On a kernel whose transparent huge pages are given only
// to memory that asks for them (`madvise`, Debian's default), every 4 KiB page of the lattice,
// the assembled matrices, the factor, the Krylov basis and the output buffers is first touched
// through a page fault. At 10⁶ unknowns those faults took 0.2 s of model building, 0.6 s of
// assembly and 2 s of outputs; glibc's malloc asks for huge pages when its tunable
// glibc.malloc.hugetlb=1 is set, and that can only be set before the program starts.
namespace chladni::cli {

/// For the commands that solve (run, drive, sweep): when the kernel gives huge pages on request
/// and the tunable is not set yet, executes this program again with it set (same arguments,
/// same process id). Returns without doing anything otherwise, when CHLADNI_HUGEPAGES=0, when
/// the program is not itself (a tool such as valgrind runs it), or when the exec fails.
void restart_with_huge_pages(int argc, char** argv);

}  // namespace chladni::cli
