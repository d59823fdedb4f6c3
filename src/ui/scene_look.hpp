// What the canvas draws besides the path and the ball, derived from the scene: the sprite and
// the reference image read from disk (io/image_file.hpp) when their paths or the scene's file
// change, and the heading track (core/heading.hpp) rebuilt when the motion or the object changes.
// A file that cannot be read is one status-bar message per path, and the scene is left as it is
// (the path stays in the document and saves back; the sprite falls back to the arrow).
#pragma once

#include "status_bar.hpp"

#include <core/heading.hpp>
#include <io/image_file.hpp>
#include <render/object_drawing.hpp>
#include <render/reference_layer.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mp {

class SceneLook {
public:
    // Once a frame, before drawing. `motion` may be null (an invalid or incomplete scene).
    // `revision` is the document's revision of `scene` (equal revisions mean equal scenes,
    // document.hpp). Cost: nothing when the revision, the file and the motion are those of the
    // last call; else O(points) comparisons, a file read when a path changed, and a heading track
    // (make_heading_track) when the motion or object changed and the shape is not the ball.
    void sync(const Scene& scene, const std::filesystem::path& scene_file, const Motion* motion,
              std::uint64_t revision, StatusBar& status, double now);

    // The reference layer, or null when the scene has none or it could not be read.
    const ReferenceLayer* reference() const { return m_reference ? &m_layer : nullptr; }
    // The object at `sample` (precondition: sync() saw this motion).
    ObjectDrawing object(const Scene& scene, const Motion& motion,
                         const MotionSample& sample) const;
    const HeadingTrack& heading() const { return m_track; }
    // The heading's angular speed (rad/s) at `samples` evenly spaced t = i / (samples - 1) over
    // `motion`, for the object window's plot (precondition as object(), samples >= 2). Computed
    // again only when the heading track was rebuilt or `samples` changed.
    const std::vector<float>& angular_speeds(const Motion& motion, int samples);
    // The last read errors (empty when fine): shown in the windows beside the path fields.
    const std::string& reference_error() const { return m_reference_error; }
    const std::string& sprite_error() const { return m_sprite_error; }

private:
    // Reads `spec_path` when its resolved path differs from `loaded`; reports a failure once.
    void load(const std::filesystem::path& scene_file, const std::string& spec_path,
              const char* field, std::string& loaded, std::optional<RgbaImage>& image,
              std::string& error, StatusBar& status, double now);

    std::string m_reference_path, m_sprite_path; // resolved paths of what is loaded (or failed)
    std::optional<RgbaImage> m_reference, m_sprite;
    std::string m_reference_error, m_sprite_error;
    std::uint64_t m_revision = 0; // of the loaded pixels (ImagePixels::revision)
    ReferenceLayer m_layer;

    // What the last sync() saw.
    bool m_synced = false;
    std::uint64_t m_synced_revision = 0;
    std::filesystem::path m_synced_file;
    const Motion* m_synced_motion = nullptr;

    const Motion* m_track_motion = nullptr;
    CurveSpec m_track_curve;
    MotionSpec m_track_timing;
    MovingObject m_track_object;
    HeadingTrack m_track;
    std::uint64_t m_track_builds = 0; // how many times m_track was built

    std::vector<float> m_omega; // angular_speeds(), from build m_omega_build of the track
    std::uint64_t m_omega_build = 0;
};

} // namespace mp
