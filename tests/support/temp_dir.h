// TempDir: a fresh folder under the system's temporary directory ($TMPDIR, else /tmp) for one
// test, removed with everything in it when the object goes (even after a test made it read-only).
// Header-only; any thread, one owner.
#pragma once

#include <stdlib.h>  // mkdtemp

#include <filesystem>
#include <stdexcept>
#include <string>

namespace kestrel::testing {

class TempDir {
  public:
    // `prefix` names the folder (prefix-XXXXXX), so a leftover one says which test made it.
    explicit TempDir(const std::string& prefix = "kestrel-test") {
        std::string pattern =
            (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
        if (::mkdtemp(pattern.data()) == nullptr)
            throw std::runtime_error("mkdtemp failed for " + pattern);
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                     std::filesystem::perm_options::add, ec);
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    std::filesystem::path path_;
};

}  // namespace kestrel::testing
