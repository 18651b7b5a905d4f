// POPSIM_UNDER_ASAN is defined when the tests are built with AddressSanitizer (clang or g++):
// the few tests whose statistics take minutes under it skip there, with a reason, because the
// release build runs them and the sanitizers' concern, memory, is covered by the faster tests.
#pragma once

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define POPSIM_UNDER_ASAN 1
#endif
#endif
#ifdef __SANITIZE_ADDRESS__
#define POPSIM_UNDER_ASAN 1
#endif
