#pragma once
/// \file
/// Faulting large buffers in at once. On the virtual machines dqanim runs on, a page fault costs
/// about 20 µs, so touching a fresh 4 KiB page at a time dominated some jobs: the ~1500 pages of
/// a decoded 1920×1080 frame took longer than decoding it (30 ms against 6 ms populated), and the
/// ~90,000 pages of a million-key trajectory track most of its 1.4 s.
///
/// adviseHugePages() asks for transparent huge pages (madvise MADV_HUGEPAGE) over the whole 2 MiB
/// pages inside the buffer, then MADV_POPULATE_WRITE over all of it, before anything touches it.
/// Advice only: a kernel without either (MADV_POPULATE_WRITE needs Linux 5.14) refuses it and the
/// pages fault in one at a time as before. Buffers under 1 MiB are left alone (they sit in the
/// heap's own pages).

#include <cstddef>
#include <vector>

namespace dqanim {

/// The advice above for `bytes` bytes from `data`.
void adviseHugePages(void* data, std::size_t bytes);

/// v.reserve(count), then adviseHugePages() over the reserved elements.
template <class T>
void reserveWithHugePages(std::vector<T>& v, std::size_t count) {
  v.reserve(count);
  adviseHugePages(v.data(), count * sizeof(T));
}

}  // namespace dqanim
