#include "kestrel/widgets/cloud_lod.h"

namespace kestrel::widgets {

std::size_t lodStride(std::size_t count, std::size_t budget) {
    if (budget == 0) budget = 1;
    std::size_t stride = 1;
    // Drawn points for a stride s: ceil(count / s).
    while ((count + stride - 1) / stride > budget)
        stride *= 2;
    return stride;
}

}  // namespace kestrel::widgets
