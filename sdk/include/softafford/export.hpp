// Symbol visibility of SDK classes. Plugins build with -fvisibility=hidden; classes whose
// type information must be shared between the host and plugins (exceptions thrown across
// the interfaces) are exported from libsoftafford_sdk.so.
#pragma once

#if defined(__GNUC__)
#define SOFTAFFORD_API __attribute__((visibility("default")))
#else
#define SOFTAFFORD_API
#endif
