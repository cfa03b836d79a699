// Result<T> in this codec's namespace: the drivers' shared value-or-error
// (kestrel/drivers/result.h).
#pragma once

#include "kestrel/drivers/result.h"

namespace kestrel::drivers::scip2 {

using kestrel::drivers::Result;

}  // namespace kestrel::drivers::scip2
