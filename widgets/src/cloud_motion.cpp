#include "kestrel/widgets/cloud_motion.h"

#include <cmath>

namespace kestrel::widgets {

CameraMotion::CameraMotion(double rest_ms)
    : rest_ms_(std::isfinite(rest_ms) && rest_ms >= 0 ? rest_ms : kDefaultRestMs) {}

void CameraMotion::hold() {
    held_ = true;
}

void CameraMotion::release() {
    held_ = false;
    step_until_.reset();  // a release is an explicit end: refine now
}

void CameraMotion::step(double now_ms) {
    if (!std::isfinite(now_ms)) return;
    step_until_ = now_ms + rest_ms_;
}

bool CameraMotion::moving(double now_ms) const {
    return held_ || (step_until_ && now_ms < *step_until_);
}

std::optional<double> CameraMotion::restsAt() const {
    if (held_) return std::nullopt;
    return step_until_;
}

}  // namespace kestrel::widgets
