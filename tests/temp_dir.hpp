// A fresh empty directory under the system temp dir (mkdtemp), removed with what it holds when the
// object dies; path() is empty when mkdtemp failed. Header-only,
// for the suites that have no support library of their own (core_tests, io_tests).
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#include <stdlib.h>

namespace mp::test {

class TempDir {
public:
    TempDir() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "motionpath-test-XXXXXX").string();
        if (::mkdtemp(pattern.data())) m_path = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        if (!m_path.empty()) std::filesystem::remove_all(m_path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }

private:
    std::filesystem::path m_path;
};

} // namespace mp::test
