#include "partfeed/version.h"

namespace partfeed {

// Compiled into the library, so that it reports the build that is linked.
const char* version() { return PARTFEED_VERSION_STRING; }

}  // namespace partfeed
