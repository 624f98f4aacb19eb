// IndexLoop: a face's vertex indices, stored inline up to 12 entries
// (common/inline_vector.h); longer loops move to the heap.
#pragma once

#include "common/inline_vector.h"

namespace fcg::geometry {

using IndexLoop = InlineVector<int, 12>;

}  // namespace fcg::geometry
