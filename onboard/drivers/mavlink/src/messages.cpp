#include "kestrel/drivers/mavlink/messages.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace kestrel::drivers::mavlink {

std::string StatusText::textString() const {
    const auto end = std::find(text.begin(), text.end(), '\0');
    return std::string(text.begin(), end);
}

void StatusText::setText(std::string_view s) {
    text.fill('\0');
    std::copy_n(s.begin(), std::min(s.size(), text.size()), text.begin());
}

namespace {

template <class M>
MessageInfo infoOf() {
    return {M::kId, M::kName, M::kCrcExtra, basePayloadLength<M>(), maxPayloadLength<M>()};
}

template <class... M>
std::array<MessageInfo, sizeof...(M)> infoTable(std::variant<M...>*) {
    std::array<MessageInfo, sizeof...(M)> t{infoOf<M>()...};
    std::sort(t.begin(), t.end(),
              [](const MessageInfo& a, const MessageInfo& b) { return a.id < b.id; });
    return t;
}

const std::array<MessageInfo, std::variant_size_v<AnyMessage>>& table() {
    static const auto t = infoTable(static_cast<AnyMessage*>(nullptr));
    return t;
}

template <class... M>
std::optional<AnyMessage> unpackAny(std::uint32_t id, std::span<const std::uint8_t> payload,
                                    std::variant<M...>*) {
    std::optional<AnyMessage> out;
    // The first alternative whose id matches unpacks; || stops the fold there.
    (void)((id == M::kId ? (out = unpack<M>(payload), true) : false) || ...);
    return out;
}

}  // namespace

std::span<const MessageInfo> knownMessages() {
    return table();
}

const MessageInfo* messageInfo(std::uint32_t id) {
    const auto& t = table();
    const auto it = std::lower_bound(
        t.begin(), t.end(), id, [](const MessageInfo& m, std::uint32_t v) { return m.id < v; });
    return it != t.end() && it->id == id ? &*it : nullptr;
}

std::optional<AnyMessage> unpackMessage(std::uint32_t id, std::span<const std::uint8_t> payload) {
    return unpackAny(id, payload, static_cast<AnyMessage*>(nullptr));
}

std::vector<std::uint8_t> packMessage(const AnyMessage& m) {
    return std::visit([](const auto& msg) { return pack(msg); }, m);
}

std::uint32_t messageId(const AnyMessage& m) {
    return std::visit([](const auto& msg) { return std::decay_t<decltype(msg)>::kId; }, m);
}

}  // namespace kestrel::drivers::mavlink
