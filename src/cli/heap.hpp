// The process heap of a formsim command: set up once, at the start of main.
#pragma once

namespace formsim::cli {

/// Keeps freed memory in the heap for reuse instead of returning it to the kernel, and backs
/// the heap with transparent huge pages where the kernel offers them (THP "madvise" or
/// "always"). A run touches a few MB of fresh memory: the map's fields, the particle sets, the
/// recorded series, HDF5's buffers; with 4 KB pages each first touch is a page fault
/// (about 2,000 a run), with 2 MB pages a few. Changes no result, only where memory lives.
void setUpHeap();

}  // namespace formsim::cli
