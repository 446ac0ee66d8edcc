/* Skog: the umbrella header. */
#ifndef SKOG_H
#define SKOG_H

#include "version.h"
#include "error.h"
#include "terrain.h"
#include "tyre.h"
#include "soil.h"

#endif /* SKOG_H */
