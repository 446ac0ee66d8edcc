/* The version of the library that is actually loaded. */
#include "skog/version.h"

unsigned skog_version_number(void) { return SKOG_VERSION_NUMBER; }

const char *skog_version_string(void) { return SKOG_VERSION_STRING; }
