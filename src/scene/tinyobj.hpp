// tinyobjloader's declarations, included the one way lambert includes them. Debian ships it as a
// compiled library (libtinyobjloader), so only the header is needed; its warnings are not lambert's.
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include <tiny_obj_loader.h>
#pragma GCC diagnostic pop
