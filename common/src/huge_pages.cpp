// Faulting large buffers in at once (see huge_pages.hpp).
#include "dqanim/common/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace dqanim {

void adviseHugePages(void* data, std::size_t bytes) {
  if (data == nullptr || bytes < (std::size_t{1} << 20)) return;
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#ifdef MADV_POPULATE_WRITE
  const std::uintptr_t page_first = begin & ~(kPage - 1);
  const std::uintptr_t page_last = (begin + bytes + kPage - 1) & ~(kPage - 1);
  ::madvise(reinterpret_cast<void*>(page_first), page_last - page_first, MADV_POPULATE_WRITE);
#endif
}

}  // namespace dqanim
