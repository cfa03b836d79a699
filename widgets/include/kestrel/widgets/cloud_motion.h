// CameraMotion: whether the cloud view's camera is moving — and so draws its interactive level
// of detail (cloud_lod.h), possibly without eye-dome lighting and at a reduced resolution — or at
// rest, when the full cloud is drawn once at full quality (the refined still frame).
//
//   held (a drag in progress, or an owner's / benchmark's setInteracting(true)): moving until
//   released; release: at rest at once (the next frame is the refined one);
//   step (a wheel notch, a key, any discrete camera change): moving until rest_ms after the
//   latest step, so a burst of wheel notches stays interactive and refines once it ends.
//
// Times are milliseconds on any monotonic clock the caller injects. Pure, no Qt; one thread.
#pragma once

#include <optional>

namespace kestrel::widgets {

class CameraMotion {
  public:
    static constexpr double kDefaultRestMs = 300;

    explicit CameraMotion(double rest_ms = kDefaultRestMs);

    void hold();     // a continuous interaction starts (idempotent)
    void release();  // it ends: at rest unless a step is still pending
    void step(double now_ms);
    bool moving(double now_ms) const;
    bool held() const { return held_; }
    // When moving() turns false by itself (the last step's rest time); nullopt while held or
    // when no step is pending.
    std::optional<double> restsAt() const;

  private:
    double rest_ms_;
    bool held_ = false;
    std::optional<double> step_until_;
};

}  // namespace kestrel::widgets
