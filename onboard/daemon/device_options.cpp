#include "device_options.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace kestrel::daemon {
namespace {

// "driver:rest" → rest, when the driver matches; the error names what was expected.
std::optional<std::string_view> body(std::string_view text, std::string_view driver,
                                     std::string_view option, std::string* error) {
    const std::string prefix = std::string(driver) + ":";
    if (text.substr(0, prefix.size()) != prefix) {
        *error = std::string(option) + " '" + std::string(text) + "': expected " + prefix +
                 "PATH (the only " + std::string(option.substr(2)) + " driver is " +
                 std::string(driver) + ")";
        return std::nullopt;
    }
    const std::string_view rest = text.substr(prefix.size());
    if (rest.empty()) {
        *error = std::string(option) + " '" + std::string(text) + "': no device path";
        return std::nullopt;
    }
    return rest;
}

// Splits a trailing ":DIGITS" off `text` (nullopt number when there is none).
std::pair<std::string_view, std::optional<unsigned>> trailingNumber(std::string_view text) {
    const auto colon = text.rfind(':');
    if (colon == std::string_view::npos || colon + 1 == text.size()) return {text, std::nullopt};
    const std::string_view digits = text.substr(colon + 1);
    unsigned value = 0;
    const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (err != std::errc() || end != digits.data() + digits.size()) return {text, std::nullopt};
    return {text.substr(0, colon), value};
}

}  // namespace

std::optional<drivers::scip2::Scip2Config> parseLidarSpec(std::string_view text,
                                                          std::string* error) {
    const auto rest = body(text, "scip2", "--lidar", error);
    if (!rest) return std::nullopt;
    const auto endpoint = drivers::scip2::parseEndpoint(*rest);
    if (!endpoint) {
        *error = "--lidar '" + std::string(text) + "': " + endpoint.error();
        return std::nullopt;
    }
    drivers::scip2::Scip2Config c;
    c.endpoint = std::string(*rest);
    if (auto why = drivers::scip2::validate(c)) {
        *error = "--lidar '" + std::string(text) + "': " + *why;
        return std::nullopt;
    }
    return c;
}

std::optional<drivers::xbus::XbusSerialConfig> parseImuSpec(std::string_view text,
                                                            std::string* error) {
    const auto rest = body(text, "xbus", "--imu", error);
    if (!rest) return std::nullopt;
    const auto [path, baud] = trailingNumber(*rest);
    drivers::xbus::XbusSerialConfig c;
    c.path = std::string(path);
    if (baud) c.baud = *baud;
    if (auto why = drivers::xbus::validate(c)) {
        *error = "--imu '" + std::string(text) + "': " + *why;
        return std::nullopt;
    }
    return c;
}

std::optional<drivers::srf02::Srf02SerialConfig> parseSonarSpec(std::string_view text,
                                                                std::string* error) {
    const auto rest = body(text, "srf02", "--sonar", error);
    if (!rest) return std::nullopt;
    const auto [path, address] = trailingNumber(*rest);
    drivers::srf02::Srf02SerialConfig c;
    c.path = std::string(path);
    if (address) {
        if (*address > 0x0F) {
            *error = "--sonar '" + std::string(text) + "': address " + std::to_string(*address) +
                     " above 15 (the SRF02's serial addresses are 0..15)";
            return std::nullopt;
        }
        c.address = static_cast<std::uint8_t>(*address);
    }
    if (auto why = drivers::srf02::validate(c)) {
        *error = "--sonar '" + std::string(text) + "': " + *why;
        return std::nullopt;
    }
    return c;
}

std::optional<drivers::mavlink::FcLinkConfig> parseFcSpec(std::string_view text,
                                                          std::string* error) {
    const auto rest = body(text, "mavlink", "--fc", error);
    if (!rest) return std::nullopt;
    const auto endpoint = drivers::mavlink::parseEndpoint(*rest);
    if (!endpoint) {
        *error = "--fc '" + std::string(text) + "': " + endpoint.error();
        return std::nullopt;
    }
    drivers::mavlink::FcLinkConfig c;
    c.link.endpoint = *endpoint;
    if (auto why = drivers::mavlink::validate(c)) {
        *error = "--fc '" + std::string(text) + "': " + *why;
        return std::nullopt;
    }
    return c;
}

std::optional<drivers::mavlink::SigningKey> loadFcKey(const std::string& path, std::string* error) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const auto perms = fs::status(path, ec).permissions();
    if (ec) {
        *error = "--fc-key " + path + ": cannot be read (" + ec.message() + ")";
        return std::nullopt;
    }
    // The key lets anyone who reads it command the vehicle: as the RLLC key, owner-only.
    if ((perms & (fs::perms::group_all | fs::perms::others_all)) != fs::perms::none) {
        *error = "--fc-key " + path + ": readable by group or others; chmod 600 it";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = "--fc-key " + path + ": cannot be read";
        return std::nullopt;
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    auto key = drivers::mavlink::parseSigningKey(bytes);
    if (!key) {
        *error = "--fc-key " + path + ": " + key.error();
        return std::nullopt;
    }
    return *key;
}

std::optional<VehicleDevices> parseVehicleFile(std::string_view text, const std::string& name,
                                               std::string* error) {
    using nlohmann::json;
    auto fail = [&](const std::string& why) -> std::optional<VehicleDevices> {
        *error = "--vehicle " + name + ": " + why;
        return std::nullopt;
    };
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        return fail(std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object()) return fail("expected a JSON object with lidar, imu, sonar and fc");
    VehicleDevices out;
    auto only = [&](const json& object, const std::string& where,
                    std::initializer_list<const char*> keys) -> std::optional<std::string> {
        if (!object.is_object()) return where + " must be an object";
        for (const auto& [key, value] : object.items()) {
            bool known = false;
            for (const char* k : keys)
                known = known || key == k;
            if (!known) return "unknown key '" + key + "' in " + where;
        }
        return std::nullopt;
    };
    if (auto why = only(doc, "the file", {"lidar", "imu", "sonar", "fc"})) return fail(*why);
    auto device = [](const json& section) -> std::optional<std::string> {
        if (!section.contains("device") || !section["device"].is_string()) return std::nullopt;
        return section["device"].get<std::string>();
    };
    std::string why;
    if (doc.contains("lidar")) {
        const json& l = doc["lidar"];
        if (auto w = only(l, "lidar", {"device", "mount"})) return fail(*w);
        const auto spec = device(l);
        if (!spec) return fail("lidar needs \"device\": \"scip2:PATH\"");
        auto c = parseLidarSpec(*spec, &why);
        if (!c) return fail(why);
        if (l.contains("mount")) {
            const json& m = l["mount"];
            if (auto w = only(m, "lidar.mount", {"x", "y", "z", "yaw_deg", "upside_down"}))
                return fail(*w);
            auto number = [&](const char* key, double& out) -> bool {
                if (!m.contains(key)) return true;
                if (!m[key].is_number()) return false;
                out = m[key].get<double>();
                return std::isfinite(out) &&
                       std::abs(out) <= (std::string(key) == "yaw_deg" ? 360.0 : 2.0);
            };
            double x = 0, y = 0, z = 0, yaw = 0;
            if (!number("x", x) || !number("y", y) || !number("z", z))
                return fail("lidar.mount x, y, z must be numbers within ±2 m");
            if (!number("yaw_deg", yaw)) return fail("lidar.mount.yaw_deg must be within ±360");
            if (m.contains("upside_down")) {
                if (!m["upside_down"].is_boolean())
                    return fail("lidar.mount.upside_down must be true or false");
                c->mount.upside_down = m["upside_down"].get<bool>();
            }
            c->mount.yaw = yaw * std::numbers::pi / 180.0;
            out.mounts.lidar_offset = {x, y, z};
        }
        out.setup.lidar = std::move(*c);
    }
    if (doc.contains("imu")) {
        const json& s = doc["imu"];
        if (auto w = only(s, "imu", {"device"})) return fail(*w);
        const auto spec = device(s);
        if (!spec) return fail("imu needs \"device\": \"xbus:PATH[:BAUD]\"");
        auto c = parseImuSpec(*spec, &why);
        if (!c) return fail(why);
        out.setup.imu = std::move(*c);
    }
    if (doc.contains("sonar")) {
        const json& s = doc["sonar"];
        if (auto w = only(s, "sonar", {"device"})) return fail(*w);
        const auto spec = device(s);
        if (!spec) return fail("sonar needs \"device\": \"srf02:PATH[:ADDRESS]\"");
        auto c = parseSonarSpec(*spec, &why);
        if (!c) return fail(why);
        out.setup.sonar = std::move(*c);
    }
    if (doc.contains("fc")) {
        const json& s = doc["fc"];
        if (auto w = only(s, "fc", {"device"})) return fail(*w);
        const auto spec = device(s);
        if (!spec)
            return fail(
                "fc needs \"device\": \"mavlink:PATH[:BAUD]\" or \"mavlink:udp:ADDR:PORT\"");
        auto c = parseFcSpec(*spec, &why);
        if (!c) return fail(why);
        out.setup.fc = std::move(*c);
    }
    return out;
}

std::optional<VehicleDevices> loadVehicleDevices(const DeviceOptions& options, std::string* error) {
    VehicleDevices out;
    if (options.vehicle_file) {
        std::ifstream in(*options.vehicle_file, std::ios::binary);
        if (!in) {
            *error = "--vehicle " + *options.vehicle_file + ": cannot be read";
            return std::nullopt;
        }
        std::ostringstream text;
        text << in.rdbuf();
        auto parsed = parseVehicleFile(text.str(), *options.vehicle_file, error);
        if (!parsed) return std::nullopt;
        out = std::move(*parsed);
    }
    if (options.lidar) {
        auto c = parseLidarSpec(*options.lidar, error);
        if (!c) return std::nullopt;
        // The file's mount stays: the command line names the port, not the airframe.
        if (out.setup.lidar) c->mount = out.setup.lidar->mount;
        out.setup.lidar = std::move(*c);
    }
    if (options.imu) {
        auto c = parseImuSpec(*options.imu, error);
        if (!c) return std::nullopt;
        out.setup.imu = std::move(*c);
    }
    if (options.sonar) {
        auto c = parseSonarSpec(*options.sonar, error);
        if (!c) return std::nullopt;
        out.setup.sonar = std::move(*c);
    }
    if (options.fc) {
        auto c = parseFcSpec(*options.fc, error);
        if (!c) return std::nullopt;
        out.setup.fc = std::move(*c);
    }
    if (options.fc_key) {
        if (!out.setup.fc) {
            *error =
                "--fc-key signs the flight controller's link: it needs --fc (or \"fc\" in "
                "--vehicle)";
            return std::nullopt;
        }
        auto key = loadFcKey(*options.fc_key, error);
        if (!key) return std::nullopt;
        out.setup.fc->link.signing_key = *key;
    }
    return out;
}

}  // namespace kestrel::daemon
