#include "bgrid/bgrid.h"

extern "C" int bgrid_version_number(void) {
  return BGRID_VERSION_NUMBER;
}

extern "C" const char* bgrid_version_string(void) {
  return BGRID_VERSION_STRING;
}
