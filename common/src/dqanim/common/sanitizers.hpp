#pragma once
/// \file
/// Whether this build runs under a sanitizer that reserves shadow memory (AddressSanitizer,
/// ThreadSanitizer, MemorySanitizer). Those sanitizers reserve terabytes of address space before
/// main(), so an address-space limit (RLIMIT_AS) would stop an instrumented program at once: code
/// that limits a child's memory asks here first.

namespace dqanim {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizerShadowMemory = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
inline constexpr bool kSanitizerShadowMemory = true;
#else
inline constexpr bool kSanitizerShadowMemory = false;
#endif
#else
inline constexpr bool kSanitizerShadowMemory = false;
#endif

}  // namespace dqanim
