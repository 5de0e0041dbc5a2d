#include "sonine_version.h"

const char *sonine_version(void) { return SONINE_VERSION_STRING; }
