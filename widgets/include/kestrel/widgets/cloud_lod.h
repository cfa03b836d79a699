// Level of detail for the cloud view while the camera moves: every stride-th point is drawn, the
// stride the smallest power of two that keeps the drawn points within a budget — so the view
// stays responsive during orbit / zoom / pan with millions of points and is drawn in full as
// soon as the camera rests. A power of two, so when the cloud grows the decimated set only
// changes at doublings (an O(n) rebuild amortised over n appended points). Pure, any thread.
#pragma once

#include <cstddef>

namespace kestrel::widgets {

// 1 when count <= budget; budget 0 is treated as 1.
std::size_t lodStride(std::size_t count, std::size_t budget);

}  // namespace kestrel::widgets
