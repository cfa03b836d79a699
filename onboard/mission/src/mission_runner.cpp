#include "kestrel/mission/mission_runner.h"

#include "kestrel/protocol/message.h"

namespace kestrel::mission {

MissionRunner::MissionRunner(MissionScript script, double reached_timeout_s)
    : script_(std::move(script)), reached_timeout_(reached_timeout_s) {}

const MissionStep* MissionRunner::current() const {
    return finished() ? nullptr : &script_.steps[index_];
}

void MissionRunner::fail(std::string why) {
    failed_ = true;
    failure_ = std::move(why);
}

void MissionRunner::advance(double now) {
    ++index_;
    awaiting_reply_ = false;
    step_started_ = now;
}

std::optional<rllc::Message> MissionRunner::poll(double now, const MissionProgress& progress) {
    if (finished() || awaiting_reply_) return std::nullopt;
    const MissionStep& step = script_.steps[index_];
    if (!step_started_) step_started_ = now;
    if (!started_) {
        if (!progress.ready) {
            if (now - *step_started_ > reached_timeout_) {
                fail("the vehicle did not become ready within " +
                     rllc::formatNumber(reached_timeout_, 0) + " s");
            }
            return std::nullopt;
        }
        started_ = true;
        step_started_ = now;
    }
    if (step.command.verb == "WAIT") {
        const auto seconds = waitSeconds(step.command);
        if (seconds) {
            if (now - *step_started_ >= *seconds) advance(now);
        } else if (progress.target_abandoned) {
            fail("line " + std::to_string(step.line) +
                 ": WAIT reached: " + *progress.target_abandoned);
        } else if (progress.target_reached) {
            advance(now);
        } else if (now - *step_started_ > reached_timeout_) {
            fail("line " + std::to_string(step.line) + ": WAIT reached timed out after " +
                 rllc::formatNumber(reached_timeout_, 0) + " s");
        }
        return std::nullopt;
    }
    awaiting_reply_ = true;
    return step.command;
}

void MissionRunner::onReply(double now, const rllc::Message& reply) {
    if (finished() || !awaiting_reply_) return;
    const MissionStep& step = script_.steps[index_];
    if (reply.verb == "OK") {
        advance(now);
        return;
    }
    std::string text = reply.verb;
    for (const auto& a : reply.args)
        text += " " + a;
    fail("line " + std::to_string(step.line) + ": " + step.command.verb + " refused: " + text);
}

}  // namespace kestrel::mission
