#pragma once

// MOTION_ASAN / MOTION_TSAN: 1 when this translation unit is built with AddressSanitizer or
// ThreadSanitizer (gcc spells it __SANITIZE_*__, clang __has_feature), else 0.

#if defined(__SANITIZE_ADDRESS__)
#define MOTION_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MOTION_ASAN 1
#endif
#endif
#ifndef MOTION_ASAN
#define MOTION_ASAN 0
#endif

#if defined(__SANITIZE_THREAD__)
#define MOTION_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define MOTION_TSAN 1
#endif
#endif
#ifndef MOTION_TSAN
#define MOTION_TSAN 0
#endif
