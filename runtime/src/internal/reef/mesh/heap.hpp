#pragma once
// How the process takes memory from the kernel, tuned for the mesher.

namespace reef {

// Mesh_3 builds its triangulation in tens of megabytes of fresh memory; taken from the
// kernel 4 kB page by page, and mapped afresh for every large block, that cost about 15%
// of a preview here. Called once at the start of a program, before any thread, this has
// glibc grow its heap in one large step, keep what is freed, and asks the kernel for
// transparent huge pages there (as glibc's own `glibc.malloc.hugetlb=1` tunable would, but
// that is read only from the environment at start-up). Output does not change. Elsewhere
// than glibc on Linux, and under a sanitizer's allocator, it does nothing.
void prepare_heap_for_meshing();

}  // namespace reef
