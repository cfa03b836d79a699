#include "kestrel/widgets/cloud_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kestrel::widgets {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

void writeFloats(std::ostream& out, const std::vector<std::array<float, 3>>& points) {
    // x86 and ARM are little endian, which both binary formats here are.
    static_assert(sizeof(std::array<float, 3>) == 12);
    out.write(reinterpret_cast<const char*>(points.data()),
              static_cast<std::streamsize>(points.size() * sizeof(points[0])));
}

bool fail(std::string* error, const std::string& text) {
    if (error) *error = text;
    return false;
}

}  // namespace

std::optional<CloudFormat> cloudFormatForPath(const std::string& path) {
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    if (ext == ".ply") return CloudFormat::Ply;
    if (ext == ".pcd") return CloudFormat::Pcd;
    if (ext == ".csv") return CloudFormat::Csv;
    if (ext == ".xyz") return CloudFormat::Xyz;
    return std::nullopt;
}

bool writeCloud(const std::string& path, CloudFormat format,
                const std::vector<std::array<float, 3>>& points, std::string* error) {
    const std::string part = path + ".part";
    {
        std::ofstream out(part, std::ios::binary | std::ios::trunc);
        if (!out) return fail(error, "cannot write " + path + ": " + std::strerror(errno));
        switch (format) {
            case CloudFormat::Ply:
                out << "ply\nformat binary_little_endian 1.0\ncomment Kestrel inspection cloud, "
                       "metres, world frame\nelement vertex "
                    << points.size()
                    << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
                writeFloats(out, points);
                break;
            case CloudFormat::Pcd:
                out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
                       "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
                    << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
                    << points.size() << "\nDATA binary\n";
                writeFloats(out, points);
                break;
            case CloudFormat::Csv:
            case CloudFormat::Xyz: {
                const bool csv = format == CloudFormat::Csv;
                if (csv) out << "x,y,z\n";
                char line[96];
                for (const auto& p : points) {
                    const int n = std::snprintf(line, sizeof line,
                                                csv ? "%.9g,%.9g,%.9g\n" : "%.9g %.9g %.9g\n", p[0],
                                                p[1], p[2]);
                    out.write(line, n);
                }
                break;
            }
        }
        out.flush();
        if (!out) {
            std::error_code ec;
            std::filesystem::remove(part, ec);
            return fail(error, "cannot write " + path + ": " + std::strerror(errno));
        }
    }
    std::error_code ec;
    std::filesystem::rename(part, path, ec);
    if (ec) {
        std::filesystem::remove(part, ec);
        return fail(error, "cannot write " + path + ": " + ec.message());
    }
    return true;
}

namespace {

using Points = std::vector<std::array<float, 3>>;

std::optional<Points> readBinaryFloats(std::istream& in, std::size_t count, std::size_t stride,
                                       const std::string& path, std::string* error) {
    if (stride < 12) {
        fail(error, path + ": x y z must be the first three float fields");
        return std::nullopt;
    }
    Points pts(count);
    std::vector<char> rec(stride);
    for (std::size_t i = 0; i < count; ++i) {
        if (!in.read(rec.data(), static_cast<std::streamsize>(stride))) {
            fail(error, path + ": truncated after " + std::to_string(i) + " of " +
                            std::to_string(count) + " points");
            return std::nullopt;
        }
        std::memcpy(pts[i].data(), rec.data(), 12);
    }
    return pts;
}

std::optional<Points> readAsciiRows(std::istream& in, std::size_t count, const std::string& path,
                                    std::string* error) {
    Points pts;
    pts.reserve(count);
    std::string line;
    while (pts.size() < count && std::getline(in, line)) {
        std::istringstream ls(line);
        std::array<float, 3> p{};
        if (!(ls >> p[0] >> p[1] >> p[2])) {
            fail(error, path + ": bad point row " + std::to_string(pts.size() + 1));
            return std::nullopt;
        }
        pts.push_back(p);
    }
    if (pts.size() != count) {
        fail(error,
             path + ": " + std::to_string(pts.size()) + " of " + std::to_string(count) + " points");
        return std::nullopt;
    }
    return pts;
}

std::optional<Points> readPly(std::istream& in, const std::string& path, std::string* error) {
    std::string line, fmt;
    std::size_t count = 0, stride = 0, props = 0;
    bool in_vertex = false, xyz_first = true;
    const char* names[] = {"x", "y", "z"};
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string key;
        ls >> key;
        if (key == "format") {
            ls >> fmt;
        } else if (key == "element") {
            std::string name;
            ls >> name;
            in_vertex = name == "vertex";
            if (in_vertex) ls >> count;
        } else if (key == "property" && in_vertex) {
            std::string type, name;
            ls >> type >> name;
            if (props < 3 && (type != "float" && type != "float32")) xyz_first = false;
            if (props < 3 && name != names[props]) xyz_first = false;
            stride += (type == "double" || type == "float64") ? 8 : 4;
            ++props;
        } else if (key == "end_header") {
            break;
        }
    }
    if (!xyz_first || props < 3) {
        fail(error, path + ": x y z must be the first three float vertex properties");
        return std::nullopt;
    }
    if (fmt == "binary_little_endian") return readBinaryFloats(in, count, stride, path, error);
    if (fmt == "ascii") return readAsciiRows(in, count, path, error);
    fail(error, path + ": unsupported PLY format '" + fmt + "'");
    return std::nullopt;
}

std::optional<Points> readPcd(std::istream& in, const std::string& path, std::string* error) {
    std::string line, fields, data;
    std::size_t count = 0, stride = 0;
    bool floats = true;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string key;
        ls >> key;
        if (key == "FIELDS") {
            std::getline(ls, fields);
        } else if (key == "SIZE") {
            std::size_t s;
            while (ls >> s)
                stride += s;
        } else if (key == "TYPE") {
            std::string t;
            for (int k = 0; k < 3 && ls >> t; ++k)
                floats = floats && t == "F";
        } else if (key == "POINTS") {
            ls >> count;
        } else if (key == "DATA") {
            ls >> data;
            break;
        }
    }
    if (fields.rfind(" x y z", 0) != 0 || !floats) {
        fail(error, path + ": x y z must be the first three float fields");
        return std::nullopt;
    }
    if (data == "binary") return readBinaryFloats(in, count, stride, path, error);
    if (data == "ascii") return readAsciiRows(in, count, path, error);
    fail(error, path + ": unsupported PCD data '" + data + "'");
    return std::nullopt;
}

std::optional<Points> readCsv(std::istream& in, const std::string& path, std::string* error) {
    Points pts;
    std::string line;
    std::size_t row = 0;
    while (std::getline(in, line)) {
        ++row;
        if (row == 1 && line.rfind("x,y,z", 0) == 0) continue;
        if (line.empty()) continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ls(line);
        std::array<float, 3> p{};
        if (!(ls >> p[0] >> p[1] >> p[2])) {
            fail(error, path + ":" + std::to_string(row) + ": expected x,y,z");
            return std::nullopt;
        }
        pts.push_back(p);
    }
    return pts;
}

}  // namespace

std::optional<std::vector<std::array<float, 3>>> readCloud(const std::string& path,
                                                           std::string* error) {
    const auto format = cloudFormatForPath(path);
    if (!format) {
        fail(error, path + ": unknown cloud format (expected .ply, .pcd, .csv or .xyz)");
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        fail(error, path + ": " + std::strerror(errno));
        return std::nullopt;
    }
    switch (*format) {
        case CloudFormat::Ply:
            return readPly(in, path, error);
        case CloudFormat::Pcd:
            return readPcd(in, path, error);
        case CloudFormat::Csv:
        case CloudFormat::Xyz:
            return readCsv(in, path, error);
    }
    return std::nullopt;
}

}  // namespace kestrel::widgets
