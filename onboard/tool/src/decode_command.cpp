#include "decode_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "command_line.h"
#include "kestrel/blackbox/raw_replay.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/signing.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"
#include "kestrel/drivers/scip2/info.h"
#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/drivers/scip2/stream_decoder.h"
#include "kestrel/drivers/srf02/reply.h"
#include "kestrel/drivers/xbus/error_message.h"
#include "kestrel/drivers/xbus/mtdata2.h"
#include "kestrel/drivers/xbus/stream_decoder.h"
#include "kestrel/onboard/json_figure.h"

namespace kestrel::tool {

namespace {

using json = nlohmann::ordered_json;

template <std::size_t N>
json values(const std::optional<drivers::xbus::FloatItem<N>>& item) {
    return item ? json(item->v) : json(nullptr);
}

std::string hex(std::span<const std::uint8_t> bytes) {
    std::ostringstream s;
    for (std::uint8_t b : bytes)
        s << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(b);
    return s.str();
}

json xbusMessage(const drivers::xbus::Message& m, std::uint64_t index) {
    namespace xb = drivers::xbus;
    json j{{"index", index}, {"mid", m.mid}, {"message", xb::messageName(m.mid)}};
    if (m.mid == xb::mid::kMtData2) {
        const xb::MtData2Parse p = xb::parseMtData2(m.data);
        if (!p.data) {
            j["error"] = *p.error;
            return j;
        }
        const xb::MtData2& d = *p.data;
        const auto opt = [&](const char* key, const auto& v) {
            if (v) j[key] = *v;
        };
        opt("packet_counter", d.packet_counter);
        opt("sample_time_fine", d.sample_time_fine);
        opt("sample_time_coarse", d.sample_time_coarse);
        opt("status_word", d.status_word);
        opt("status_byte", d.status_byte);
        if (d.euler_angles) j["euler_deg"] = values(d.euler_angles);
        if (d.quaternion) j["quaternion"] = values(d.quaternion);
        if (d.acceleration) j["acceleration"] = values(d.acceleration);
        if (d.free_acceleration) j["free_acceleration"] = values(d.free_acceleration);
        if (d.rate_of_turn) j["rate_of_turn"] = values(d.rate_of_turn);
        if (d.magnetic_field) j["magnetic_field"] = values(d.magnetic_field);
        if (d.temperature) j["temperature"] = d.temperature->v[0];
        opt("baro_pressure_pa", d.baro_pressure);
        if (d.lat_lon) j["lat_lon"] = values(d.lat_lon);
        j["items"] = d.items.size();
        if (!d.unsupported.empty()) j["unsupported"] = d.unsupported;
    } else if (m.mid == xb::mid::kError) {
        if (const auto e = xb::parseError(m.data)) {
            j["code"] = e->code;
            j["error"] = e->name;
        } else {
            j["error"] = "Error message without a code";
        }
    } else {
        j["data"] = hex(m.data);
    }
    return j;
}

// The plain-text line: the JSON object's fields as key=value, arrays comma-separated.
std::string textLine(const json& j) {
    std::ostringstream s;
    bool first = true;
    for (const auto& [key, value] : j.items()) {
        if (!first) s << ' ';
        first = false;
        s << key << '=';
        if (value.is_array()) {
            for (std::size_t i = 0; i < value.size(); ++i)
                s << (i ? "," : "") << onboard::dump(value[i]);
        } else if (value.is_string()) {
            s << value.get<std::string>();
        } else {
            s << onboard::dump(value);
        }
    }
    return s.str();
}

int decodeXbus(const std::vector<std::uint8_t>& bytes, bool as_json, std::ostream& out,
               std::ostream& err) {
    drivers::xbus::StreamDecoder decoder;
    std::vector<drivers::xbus::Message> messages;
    decoder.feed(bytes, messages);
    std::uint64_t index = 0, malformed = 0;
    for (const auto& m : messages) {
        const json j = xbusMessage(m, index++);
        if (m.mid == drivers::xbus::mid::kMtData2 && j.contains("error")) ++malformed;
        out << (as_json ? onboard::dump(j) : textLine(j)) << '\n';
    }
    const auto& s = decoder.stats();
    err << "xbus: " << s.messages << " messages, " << s.checksum_failures << " checksum failures, "
        << s.skipped_bytes << " bytes skipped, " << s.oversize_frames << " oversize headers, "
        << malformed << " malformed MTData2, " << decoder.buffered()
        << " bytes of an unfinished frame at the end\n";
    return 0;
}

int decodeScip2(const std::vector<std::uint8_t>& bytes, bool as_json, std::ostream& out,
                std::ostream& err) {
    namespace sc = drivers::scip2;
    sc::StreamDecoder decoder;
    std::optional<sc::ScanGeometry> geometry;
    std::uint64_t index = 0, scans = 0, bad_scans = 0;
    for (const sc::DecodeEvent& event : decoder.feed(std::span<const std::uint8_t>(bytes))) {
        json j{{"index", index++}};
        if (const auto* e = std::get_if<sc::DecodeError>(&event)) {
            j["error"] = e->message;
            out << (as_json ? onboard::dump(j) : textLine(j)) << '\n';
            continue;
        }
        const sc::Response& r = std::get<sc::Response>(event);
        j["command"] = r.command;
        j["status"] = r.status;
        if (!r.tag.empty()) j["tag"] = r.tag;
        if (r.command == "VV") {
            if (const auto v = sc::parseVersion(r)) {
                j["vendor"] = v->vendor;
                j["product"] = v->product;
                j["firmware"] = v->firmware;
                j["protocol"] = v->protocol;
                j["serial"] = v->serial;
            } else {
                j["error"] = v.error();
            }
        } else if (r.command == "PP") {
            if (const auto g = sc::parseParameters(r)) {
                geometry = *g;
                j["model"] = g->model;
                j["dmin_mm"] = g->dmin_mm;
                j["dmax_mm"] = g->dmax_mm;
                j["ares"] = g->ares;
                j["amin"] = g->amin;
                j["amax"] = g->amax;
                j["afrt"] = g->afrt;
                j["scan_rpm"] = g->scan_rpm;
            } else {
                j["error"] = g.error();
            }
        } else if (r.command == "II") {
            if (const auto st = sc::parseState(r)) {
                j["model"] = st->model;
                j["laser"] = st->laser;
                j["mode"] = st->mode;
            } else {
                j["error"] = st.error();
            }
        } else if (sc::carriesScan(r)) {
            const auto scan = sc::decodeScan(r);
            if (!scan) {
                ++bad_scans;
                j["error"] = scan.error();
            } else {
                ++scans;
                j["timestamp_ms"] = scan->timestamp_ms;
                j["steps"] = json::array({scan->start_step, scan->end_step});
                j["values"] = scan->range_mm.size();
                if (geometry) {
                    const sc::DecodedScan d = sc::toLidarScan(*scan, *geometry, 0.0);
                    int valid = 0;
                    float lo = 0, hi = 0;
                    for (float range : d.scan.range) {
                        if (!std::isfinite(range)) continue;
                        lo = valid ? std::min(lo, range) : range;
                        hi = valid ? std::max(hi, range) : range;
                        ++valid;
                    }
                    j["valid"] = valid;
                    if (valid) j["range_m"] = json::array({lo, hi});
                    j["first_bearing_deg"] = d.scan.first_bearing * 180 / std::numbers::pi;
                    j["bearing_step_deg"] = d.scan.bearing_step * 180 / std::numbers::pi;
                } else {
                    j["bearing"] = "unknown: no PP reply before this scan";
                }
            }
        }
        out << (as_json ? onboard::dump(j) : textLine(j)) << '\n';
    }
    const auto& s = decoder.stats();
    err << "scip2: " << s.responses << " replies (" << scans << " scans), " << s.rejected
        << " rejected (" << s.checksum_failures << " checksum failures, " << s.oversize
        << " oversize), " << bad_scans << " malformed scans, " << s.bytes_discarded
        << " bytes discarded, " << decoder.bufferedBytes()
        << " bytes of an unfinished reply at the end\n";
    return 0;
}

int decodeSrf02(const std::vector<std::uint8_t>& bytes, drivers::srf02::Unit unit, bool as_json,
                std::ostream& out, std::ostream& err) {
    std::uint64_t locked = 0, no_lock = 0;
    for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) {
        const auto d = drivers::srf02::decodeRange(std::span(bytes).subspan(i, 2), unit, 0.0);
        json j{{"index", i / 2}, {"raw", d.raw ? json(*d.raw) : json(nullptr)}};
        if (d.sample) j["range_m"] = d.lock ? json(d.sample->range) : json(nullptr);
        j["lock"] = d.lock;
        if (d.error) j["error"] = *d.error;
        (d.lock ? locked : no_lock)++;
        out << (as_json ? onboard::dump(j) : textLine(j)) << '\n';
    }
    err << "srf02: " << bytes.size() / 2 << " replies, " << locked << " with lock, " << no_lock
        << " without" << (bytes.size() % 2 ? ", 1 byte left over (a truncated reply)" : "") << '\n';
    return 0;
}

// A float field as the shortest decimal that reads back to the same float (0.1f prints 0.1, not
// the 0.10000000149011612 of its double); NaN (MAVLink's "unknown") becomes null.
json mavlinkValue(float f) {
    if (!std::isfinite(f)) return onboard::figure(f);  // null
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    return std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
}
template <class T>
json mavlinkValue(T v) {
    return v;
}

// The fields of one message as JSON, named as in the definition.
struct MavlinkJson {
    json& j;
    template <class T>
    void operator()(std::string_view name, const T& v) {
        const std::string key(name);
        if constexpr (requires { v.size(); }) {
            if constexpr (std::is_same_v<typename T::value_type, char>) {
                j[key] = std::string(v.begin(), std::find(v.begin(), v.end(), '\0'));
            } else {
                json a = json::array();
                for (const auto& e : v)
                    a.push_back(mavlinkValue(e));
                j[key] = a;
            }
        } else {
            j[key] = mavlinkValue(v);
        }
    }
    void extensions() {}
};

struct MavlinkCounts {
    std::uint64_t index = 0, signed_ok = 0, signed_bad = 0, unsigned_frames = 0;
};

json mavlinkFrame(const drivers::mavlink::Frame& f, std::optional<std::uint64_t> time_us,
                  drivers::mavlink::SignatureVerifier* verifier, MavlinkCounts& counts) {
    namespace ml = drivers::mavlink;
    json j{{"index", counts.index++}};
    if (time_us) j["time_us"] = *time_us;
    j["v"] = f.version;
    j["seq"] = f.seq;
    j["sys"] = f.sysid;
    j["comp"] = f.compid;
    j["msgid"] = f.msgid;
    if (f.signature) {
        j["link"] = f.signature->link_id;
        j["sign_ts"] = f.signature->timestamp;
        if (verifier) {
            const ml::SignatureCheck c = verifier->check(f);
            (c.ok() ? counts.signed_ok : counts.signed_bad)++;
            j["signature"] = c.ok() ? std::string("ok") : c.reason;
        } else {
            j["signature"] = "not checked (no --key)";
        }
    } else if (verifier) {
        ++counts.unsigned_frames;
        j["signature"] = "none";
    }
    const auto m = ml::unpackMessage(f.msgid, f.payload);
    if (!m) {
        j["message"] = "unknown";
        j["checksum"] = "unchecked (no CRC_EXTRA for this id)";
        j["payload"] = hex(f.payload);
        return j;
    }
    std::visit(
        [&](const auto& msg) {
            using M = std::decay_t<decltype(msg)>;
            j["message"] = std::string(M::kName);
            MavlinkJson out{j};
            M::fields(msg, out);
        },
        *m);
    return j;
}

int decodeMavlink(const std::vector<std::uint8_t>& bytes, bool raw,
                  const std::optional<drivers::mavlink::SigningKey>& key, bool as_json,
                  std::ostream& out, std::ostream& err) {
    namespace ml = drivers::mavlink;
    ml::StreamDecoder decoder;
    std::optional<ml::SignatureVerifier> verifier;
    if (key) verifier.emplace(*key);
    MavlinkCounts counts;
    std::uint64_t records = 0, misaligned = 0, left_in_records = 0;
    std::size_t tail = 0;  // bytes of an unfinished record (or frame, --raw) at the end
    const auto emit = [&](const std::vector<ml::Frame>& frames, std::optional<std::uint64_t> t) {
        for (const ml::Frame& f : frames) {
            const json j = mavlinkFrame(f, t, verifier ? &*verifier : nullptr, counts);
            out << (as_json ? onboard::dump(j) : textLine(j)) << '\n';
        }
    };
    if (raw) {
        emit(decoder.feed(std::span<const std::uint8_t>(bytes)), std::nullopt);
        tail = decoder.buffered();
    } else {
        // A .tlog record: 8-byte big-endian UNIX time stamp (us), then one whole frame whose
        // length its header gives. A record that does not start with a magic byte after its
        // stamp is misaligned: step one byte and look again.
        std::size_t p = 0;
        while (p + 8 < bytes.size()) {
            const std::uint8_t magic = bytes[p + 8];
            if (magic != ml::kMagicV2 && magic != ml::kMagicV1) {
                ++misaligned;
                ++p;
                continue;
            }
            const std::size_t header = magic == ml::kMagicV2 ? ml::kHeaderV2 : ml::kHeaderV1;
            if (p + 8 + header > bytes.size()) break;
            std::size_t len = header + bytes[p + 9] + ml::kChecksumSize;
            if (magic == ml::kMagicV2 && (bytes[p + 10] & ml::kIncompatSigned))
                len += ml::kSignatureSize;
            if (p + 8 + len > bytes.size()) break;
            std::uint64_t t = 0;
            for (int i = 0; i < 8; ++i)
                t = (t << 8) | bytes[p + static_cast<std::size_t>(i)];
            ++records;
            emit(decoder.feed(std::span(bytes).subspan(p + 8, len)), t);
            // A damaged record leaves bytes in the decoder: they belong to no later record.
            left_in_records += decoder.buffered();
            decoder.reset();
            p += 8 + len;
        }
        tail = bytes.size() - p;
    }
    const auto& s = decoder.stats();
    err << "mavlink: " << s.frames << " frames (" << s.v1_frames << " MAVLink 1), "
        << s.crc_failures << " CRC failures, " << s.unchecked_frames
        << " of unknown ids (checksum not checkable), " << s.bad_flags
        << " unsupported incompat flags, " << s.skipped_bytes + left_in_records << " bytes skipped";
    if (!raw) err << ", " << records << " tlog records, " << misaligned << " bytes between records";
    err << ", " << tail << " bytes of an unfinished " << (raw ? "frame" : "record")
        << " at the end";
    if (verifier) {
        err << ", signatures: " << counts.signed_ok << " ok, " << counts.signed_bad << " refused, "
            << counts.unsigned_frames << " unsigned";
    }
    err << '\n';
    return 0;
}

struct DecodeArguments {
    std::string format, file;
    std::optional<std::string> device;
    bool as_json = false, raw = false;
    std::optional<std::string> key_path;
    drivers::srf02::Unit unit = drivers::srf02::Unit::Centimetres;
};

std::unique_ptr<CLI::App> decodeApp(DecodeArguments& d) {
    auto app = commandApp(
        "decode",
        "Decodes a raw byte capture of a device with the drivers' codecs (onboard/drivers/): one\n"
        "line per message or sample (--json: one JSON object per line), then a summary line on\n"
        "stderr with what could not be decoded (checksum failures, skipped bytes, malformed "
        "items).\nA black-box log recorded with kestrel-onboard --record-raw is decoded from its "
        "raw stream:\nevery byte the device's driver read, in order (--device: which device; by "
        "default the one\nof the format: scip2 lidar, xbus imu, srf02 sonar).\n"
        "  xbus   XSens MTi, Xbus: every message by name; MTData2 with its items (counter, sample\n"
        "         time, status word, orientation, acceleration, rate of turn, ...); Error decoded\n"
        "  scip2  Hokuyo SCIP 2.0: every reply by command and status, every line's checksum\n"
        "         verified; VV/PP/II decoded; scans (MD/MS/ME/GD/GS/GE) with their sensor time\n"
        "         stamp, valid returns and range span, bearings from the capture's PP reply (a\n"
        "         scan before any PP reply is shown by steps)\n"
        "  srf02  Devantech SRF02 serial mode: the capture read as consecutive 2-byte range "
        "replies\n         (the SRF02 sends no framing), in --unit (default cm); 0 or out of "
        "range: no lock\n"
        "  mavlink  MAVLink 1 and 2 (onboard/drivers/mavlink): by default a telemetry log (.tlog:\n"
        "         each frame preceded by its 8-byte big-endian UNIX time stamp in microseconds, "
        "as\n"
        "         QGroundControl and MAVProxy write them); --raw: a plain byte capture. One line "
        "per\n         frame: header, message name and fields (the MAVLink units, not converted); "
        "an\n         unknown message id by number with its payload in hex, its checksum "
        "unchecked (no\n         CRC_EXTRA); signed frames checked against --key (32 raw bytes or "
        "64 hex digits)\n"
        "Exit status: 0 decoded (damage is reported, not fatal), 1 unreadable file, 2 bad "
        "usage.\n");
    app->add_option("FORMAT", d.format, "the device's protocol")
        ->type_name("xbus|scip2|srf02|mavlink")
        ->required()
        ->check(CLI::IsMember({"xbus", "scip2", "srf02", "mavlink"}).description(""));
    app->add_option("FILE", d.file, "the capture, or a black-box log (.kbb)")
        ->type_name("PATH")
        ->required();
    app->add_flag("--json", d.as_json, "one JSON object per line");
    app->add_option_function<std::string>(
           "--device", [&d](const std::string& v) { d.device = v; },
           "with a log: whose bytes (default: scip2 lidar, xbus imu, srf02 sonar)")
        ->type_name("lidar|imu|sonar")
        ->check(CLI::IsMember({"lidar", "imu", "sonar"}).description(""));
    app->add_option_function<std::string>(
           "--unit",
           [&d](const std::string& v) {
               d.unit =
                   v == "in" ? drivers::srf02::Unit::Inches : drivers::srf02::Unit::Centimetres;
           },
           "srf02: the unit the ranges were measured in (default cm)")
        ->type_name("cm|in")
        ->check(CLI::IsMember({"cm", "in"}).description(""));
    app->add_flag("--raw", d.raw, "mavlink: a plain byte capture, not a .tlog");
    app->add_option_function<std::string>(
           "--key", [&d](const std::string& v) { d.key_path = v; },
           "mavlink: check signed frames against this key (32 raw bytes or 64 hex digits)")
        ->type_name("KEYFILE");
    return app;
}

}  // namespace

std::string decodeUsage() {
    DecodeArguments unused;
    return decodeApp(unused)->help();
}

int runDecode(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    DecodeArguments d;
    const auto app = decodeApp(d);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    const std::string& format = d.format;
    const std::vector<std::string> positional = {d.format, d.file};
    const std::optional<std::string>& device = d.device;
    const std::optional<std::string>& key_path = d.key_path;
    const bool as_json = d.as_json, raw = d.raw;
    const drivers::srf02::Unit unit = d.unit;
    if ((raw || key_path) && format != "mavlink") {
        err << "decode: --raw and --key are for mavlink only\n";
        return 2;
    }
    std::optional<drivers::mavlink::SigningKey> key;
    if (key_path) {
        std::ifstream kf(*key_path, std::ios::binary);
        if (!kf) {
            err << "decode: cannot open key file '" << *key_path << "'\n";
            return 1;
        }
        const std::vector<std::uint8_t> kb((std::istreambuf_iterator<char>(kf)),
                                           std::istreambuf_iterator<char>());
        const auto parsed = drivers::mavlink::parseSigningKey(kb);
        if (!parsed) {
            err << "decode: " << *key_path << ": " << parsed.error() << '\n';
            return 1;
        }
        key = *parsed;
    }
    if (std::filesystem::is_directory(positional[1])) {
        err << "decode: '" << positional[1] << "' is a folder, not a capture\n";
        return 1;
    }
    std::ifstream in(positional[1], std::ios::binary);
    if (!in) {
        err << "decode: cannot open '" << positional[1] << "'\n";
        return 1;
    }
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    if (in.bad()) {
        err << "decode: error reading '" << positional[1] << "'\n";
        return 1;
    }
    // A black-box log (a SQLite database) or its -wal: the device's received bytes from its raw
    // stream. Anything else is a capture, and --device makes no sense there.
    static constexpr std::string_view kSqlite("SQLite format 3\0", 16);
    const bool is_log = (bytes.size() >= kSqlite.size() &&
                         std::equal(kSqlite.begin(), kSqlite.end(), bytes.begin())) ||
                        positional[1].ends_with(".kbb");
    const char* natural = format == "scip2" ? "lidar" : format == "xbus" ? "imu" : "sonar";
    if (!is_log && device) {
        err << "decode: --device reads a black-box log; '" << positional[1]
            << "' is a capture (not a .kbb log)\n";
        return 2;
    }
    if (is_log && format == "mavlink") {
        err << "decode: mavlink from a black-box log: the flight-controller link is not recorded "
               "(there is none yet); give a .tlog or a raw capture\n";
        return 2;
    }
    if (is_log) {
        const std::string name = device.value_or(natural);
        std::string error;
        auto log = protocol::blackbox::LogReader::open(positional[1], &error);
        if (!log) {
            err << "decode: " << error << "\n";
            return 1;
        }
        bytes = blackbox::receivedBytes(*log, name);
        if (bytes.empty()) {
            err << "decode: '" << positional[1] << "' holds no bytes received from the " << name
                << (log->header().raw_devices.empty()
                        ? " (the log was not recorded with kestrel-onboard --record-raw)\n"
                        : " (raw devices recorded: " + log->header().raw_devices + ")\n");
            return 1;
        }
    }
    if (format == "xbus") return decodeXbus(bytes, as_json, out, err);
    if (format == "scip2") return decodeScip2(bytes, as_json, out, err);
    if (format == "mavlink") return decodeMavlink(bytes, raw, key, as_json, out, err);
    return decodeSrf02(bytes, unit, as_json, out, err);
}

}  // namespace kestrel::tool
