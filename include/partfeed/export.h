#pragma once
/* Which declarations the shared libraries export. The libraries are built
 * with hidden visibility, so only what carries PARTFEED_API (the public API
 * in these headers) is in their dynamic symbol tables; everything in src/
 * stays private. A C header, so that partfeed.h can use it too.
 *
 * Windows DLLs are not supported: each module would need its own
 * import/export macro. */

#if defined(__GNUC__) || defined(__clang__)
#define PARTFEED_API __attribute__((visibility("default")))
#else
#define PARTFEED_API
#endif
