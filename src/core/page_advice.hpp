#pragma once
// Page-level memory advice for the large series of the analysis. A page fault costs ≈ 8 µs on this
// VM, so touching 200 MB of fresh 4 KiB pages costs ≈ 0.4 s of system time; 2 MiB pages remove
// ≈ all of it. And glibc keeps freed heap chunks mapped, which inflates the peak resident memory
// of the next stage. Both are only advice: without them nothing changes but speed and RSS.
#include <cstddef>

namespace ttlsim::core {

// Asks the kernel to back the whole 2 MiB pages inside [p, p + bytes) with huge pages (Linux
// madvise MADV_HUGEPAGE; a no-op elsewhere). Call before the memory is first touched.
void advise_huge_pages(void* p, std::size_t bytes);

// Returns the heap's free pages to the system (glibc malloc_trim; a no-op elsewhere): call after
// a stage has freed its large temporaries, before the next one allocates.
void release_free_heap();

}  // namespace ttlsim::core
