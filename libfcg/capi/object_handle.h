// The struct behind the opaque fcg_object handle.
#pragma once

#include "capi/capi_common.h"
#include "fcg/object.h"
#include "polyhedron/polyhedron.h"

struct fcg_object {
    fcg::polyhedron::Polyhedron poly;
    fcg::capi::ErrorSlots errors;
};
