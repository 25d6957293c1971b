#include "planning/allocator.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace musb {

void keepFreedMemory()
{
#if defined(__GLIBC__)
    // glibc trims the top of the heap once 128 KiB lie free there. A pre-computation frees its
    // schedule tables as it ends; trimmed, the next one faulted every page in again: a third of
    // its time on the default home (docs/speed.md). 64 MiB kept is a small price beside that.
    mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
#endif
}

} // namespace musb
