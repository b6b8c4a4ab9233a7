/* version.h — bagnold's version, the one place it is written (CMake reads it). */
#ifndef BG_VERSION_H
#define BG_VERSION_H

#define BG_VERSION "0.2.0"

#endif
