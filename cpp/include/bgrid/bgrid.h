/*
 * bgrid.h - the C API of bgrid, the bounding-grid pair finder for SPH.
 *
 * Every function is callable from C, C++ and Fortran (ISO_C_BINDING). No function throws, calls
 * exit() or writes to a terminal: failures come back as a status code.
 */
#ifndef BGRID_H
#define BGRID_H

#include "bgrid/version.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * The version of the library that is linked, as 10000 * major + 100 * minor + patch.
 * Compare it with BGRID_VERSION_NUMBER to detect a header/library mismatch.
 */
int bgrid_version_number(void);

/** The version of the library that is linked, as "major.minor.patch". Never NULL. */
const char *bgrid_version_string(void);

#ifdef __cplusplus
}
#endif

#endif /* BGRID_H */
