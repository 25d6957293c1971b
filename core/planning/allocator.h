#pragma once
// How the programs ask the C library to keep memory it got back: a pre-computation frees and
// allocates the same few megabytes again and again (each replan, each preview, each run).

namespace musb {

/// Keeps freed memory in the process instead of trimming it back to the system at once, so the
/// next pre-computation does not fault its pages in again. Call once, early in main().
void keepFreedMemory();

} // namespace musb
