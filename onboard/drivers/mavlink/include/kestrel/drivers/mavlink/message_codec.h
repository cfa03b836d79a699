// The generic payload codec of the message structs in messages.h.
//
// Every message struct lists its fields in the order of the XML definition through
//   template <class Self, class V> static void fields(Self& m, V& v);
// which calls v(name, member) for each field and v.extensions() where <extensions/> stands.
// From that one list come:
//  - the wire order (MAVLink serialisation): the non-extension fields stably sorted by the size of
//    their element type, largest first (an array sorts by its element, not its total size), then
//    the extension fields in XML order, unsorted;
//  - pack/unpack: every value little-endian at its wire offset (floats as their IEEE-754 bits);
//  - crcExtraOf: the CRC_EXTRA the definition implies (see there), so that a unit test can hold
//    the field list against the published CRC_EXTRA.
// Field types: std::uint8_t ... std::int64_t, float, double, char, and std::array of those.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

namespace kestrel::drivers::mavlink {

// One field as the definition states it. `type` is the element type's MAVLink name ("uint16_t",
// "float", "char"); `count` is 1 for a scalar, the array length otherwise.
struct FieldInfo {
    std::string_view name;
    std::string_view type;
    std::size_t elem_size = 0;
    std::size_t count = 1;
    bool is_array = false;
    bool extension = false;
    std::size_t offset = 0;  // byte offset in the full (untruncated) payload
};

namespace detail {

template <class T>
struct Element {
    using type = T;
    static constexpr std::size_t count = 1;
    static constexpr bool is_array = false;
};
template <class T, std::size_t N>
struct Element<std::array<T, N>> {
    using type = T;
    static constexpr std::size_t count = N;
    static constexpr bool is_array = true;
};

template <class T>
constexpr std::string_view typeName() {
    if constexpr (std::is_same_v<T, char>)
        return "char";
    else if constexpr (std::is_same_v<T, std::uint8_t>)
        return "uint8_t";
    else if constexpr (std::is_same_v<T, std::int8_t>)
        return "int8_t";
    else if constexpr (std::is_same_v<T, std::uint16_t>)
        return "uint16_t";
    else if constexpr (std::is_same_v<T, std::int16_t>)
        return "int16_t";
    else if constexpr (std::is_same_v<T, std::uint32_t>)
        return "uint32_t";
    else if constexpr (std::is_same_v<T, std::int32_t>)
        return "int32_t";
    else if constexpr (std::is_same_v<T, std::uint64_t>)
        return "uint64_t";
    else if constexpr (std::is_same_v<T, std::int64_t>)
        return "int64_t";
    else if constexpr (std::is_same_v<T, float>)
        return "float";
    else {
        static_assert(std::is_same_v<T, double>, "not a MAVLink field type");
        return "double";
    }
}

template <std::size_t N>
using UnsignedOf = std::conditional_t<
    N == 1, std::uint8_t,
    std::conditional_t<N == 2, std::uint16_t,
                       std::conditional_t<N == 4, std::uint32_t, std::uint64_t>>>;

template <class T>
void putLittleEndian(std::uint8_t* p, T value) {
    const auto u = std::bit_cast<UnsignedOf<sizeof(T)>>(value);
    for (std::size_t i = 0; i < sizeof(T); ++i)
        p[i] = static_cast<std::uint8_t>(u >> (8 * i));
}

template <class T>
T getLittleEndian(const std::uint8_t* p) {
    UnsignedOf<sizeof(T)> u = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
        u = static_cast<UnsignedOf<sizeof(T)>>(
            u | (static_cast<UnsignedOf<sizeof(T)>>(p[i]) << (8 * i)));
    return std::bit_cast<T>(u);
}

struct InfoCollector {
    std::vector<FieldInfo> fields;
    bool in_extensions = false;
    template <class T>
    void operator()(std::string_view name, const T&) {
        using E = Element<T>;
        fields.push_back({name, typeName<typename E::type>(), sizeof(typename E::type), E::count,
                          E::is_array, in_extensions, 0});
    }
    void extensions() { in_extensions = true; }
};

// Writes each field at the offset of the field with the same XML index.
struct Packer {
    std::span<const FieldInfo> layout;  // XML order, offsets filled in
    std::uint8_t* out;
    std::size_t index = 0;
    template <class T>
    void operator()(std::string_view, const T& value) {
        std::uint8_t* p = out + layout[index++].offset;
        if constexpr (Element<T>::is_array) {
            for (std::size_t i = 0; i < value.size(); ++i)
                putLittleEndian(p + i * sizeof(typename Element<T>::type), value[i]);
        } else {
            putLittleEndian(p, value);
        }
    }
    void extensions() {}
};

struct Unpacker {
    std::span<const FieldInfo> layout;
    const std::uint8_t* in;  // the full-length, zero-extended payload
    std::size_t index = 0;
    template <class T>
    void operator()(std::string_view, T& value) {
        const std::uint8_t* p = in + layout[index++].offset;
        if constexpr (Element<T>::is_array) {
            using E = typename Element<T>::type;
            for (std::size_t i = 0; i < value.size(); ++i)
                value[i] = getLittleEndian<E>(p + i * sizeof(E));
        } else {
            value = getLittleEndian<T>(p);
        }
    }
    void extensions() {}
};

}  // namespace detail

// The fields in XML order, each with its offset in the full payload (wire order assigned).
template <class M>
const std::vector<FieldInfo>& fieldLayout() {
    static const std::vector<FieldInfo> layout = [] {
        detail::InfoCollector c;
        M m{};
        M::fields(m, c);
        std::vector<std::size_t> order(c.fields.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        // Base fields first (stably sorted by element size), extensions after in XML order.
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            const FieldInfo& fa = c.fields[a];
            const FieldInfo& fb = c.fields[b];
            if (fa.extension != fb.extension) return !fa.extension;
            if (fa.extension) return false;
            return fa.elem_size > fb.elem_size;
        });
        std::size_t offset = 0;
        for (std::size_t i : order) {
            c.fields[i].offset = offset;
            offset += c.fields[i].elem_size * c.fields[i].count;
        }
        return c.fields;
    }();
    return layout;
}

// The fields in wire order.
template <class M>
std::vector<FieldInfo> wireOrder() {
    std::vector<FieldInfo> f = fieldLayout<M>();
    std::sort(f.begin(), f.end(),
              [](const FieldInfo& a, const FieldInfo& b) { return a.offset < b.offset; });
    return f;
}

// Bytes of the full payload (every extension included) and of the base fields alone (what a
// MAVLink 1 sender puts on the wire).
template <class M>
std::size_t maxPayloadLength() {
    std::size_t n = 0;
    for (const FieldInfo& f : fieldLayout<M>())
        n += f.elem_size * f.count;
    return n;
}
template <class M>
std::size_t basePayloadLength() {
    std::size_t n = 0;
    for (const FieldInfo& f : fieldLayout<M>())
        if (!f.extension) n += f.elem_size * f.count;
    return n;
}

// CRC_EXTRA from a definition (the MAVLink generator's rule): X.25 over "NAME ", then for each
// base field in wire order "type name " (type of the element) and, for an array, one byte with
// its length; the result is low byte XOR high byte. Extensions do not take part.
std::uint8_t crcExtraOf(std::string_view message_name, std::span<const FieldInfo> wire_order);

template <class M>
std::uint8_t computedCrcExtra() {
    const auto order = wireOrder<M>();
    return crcExtraOf(M::kName, order);
}

// The full payload: every field, extensions included, nothing truncated (the v2 frame encoder
// drops the trailing zero bytes).
template <class M>
std::vector<std::uint8_t> pack(const M& m) {
    const auto& layout = fieldLayout<M>();
    std::vector<std::uint8_t> out(maxPayloadLength<M>(), 0);
    detail::Packer p{layout, out.data()};
    M::fields(m, p);
    return out;
}

// A payload of any length: a shorter one is zero-extended (MAVLink 2 truncation, a MAVLink 1
// sender or an older definition without the extensions); bytes past the full length (a newer
// definition's extensions) are ignored.
template <class M>
M unpack(std::span<const std::uint8_t> payload) {
    const auto& layout = fieldLayout<M>();
    std::vector<std::uint8_t> full(maxPayloadLength<M>(), 0);
    std::copy_n(payload.begin(), std::min(payload.size(), full.size()), full.begin());
    M m{};
    detail::Unpacker u{layout, full.data()};
    M::fields(m, u);
    return m;
}

}  // namespace kestrel::drivers::mavlink
