#include "scene_file.hpp"

#include "file_io.hpp"

namespace mp {

Expected<Scene> read_scene_file(const std::filesystem::path& path) {
    return read_scene_file(path, SceneReadOptions{});
}

namespace {

// The file as the scene reader's source: read in chunks with pread, never held whole, so a file
// near max_scene_file_bytes costs the reader a 64 KiB buffer rather than its size.
class FileSource : public SceneTextSource {
public:
    explicit FileSource(const RegularFile& file) : m_file(file) {}
    Expected<std::size_t> read_at(std::uint64_t offset, char* buffer,
                                  std::size_t capacity) override {
        return m_file.read_at(offset, buffer, capacity);
    }

private:
    const RegularFile& m_file;
};

} // namespace

Expected<Scene> read_scene_file(const std::filesystem::path& path, SceneReadOptions options) {
    Expected<RegularFile> file = RegularFile::open(path, max_scene_file_bytes);
    if (!file) return file.error();
    FileSource source(*file);
    return parse_scene(source, path.string(), options);
}

Status write_scene_file(const std::filesystem::path& path, const Scene& scene) {
    return write_file_atomically(path, scene_to_json(scene));
}

} // namespace mp
