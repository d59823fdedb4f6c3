#include "scene_look.hpp"

namespace mp {

void SceneLook::load(const std::filesystem::path& scene_file, const std::string& spec_path,
                     const char* field, std::string& loaded, std::optional<RgbaImage>& image,
                     std::string& error, StatusBar& status, double now) {
    if (spec_path.empty()) {
        loaded.clear();
        image.reset();
        error.clear();
        return;
    }
    const std::string resolved = resolve_scene_relative(scene_file, spec_path).string();
    if (resolved == loaded) return;
    loaded = resolved;
    ++m_revision;
    Expected<RgbaImage> read = read_image_file(resolved);
    if (read) {
        image = std::move(read).value();
        error.clear();
        return;
    }
    image.reset();
    error = read.error().describe();
    status.set(warning_message(std::string(field) + ": " + error,
                               "The scene is kept as it is; choose another image in the View menu"),
               now);
}

void SceneLook::sync(const Scene& scene, const std::filesystem::path& scene_file,
                     const Motion* motion, std::uint64_t revision, StatusBar& status, double now) {
    // Called twice a frame (before the status bar and before the canvas): the scene, and so
    // everything below, changes only with the revision, the file or the motion.
    if (m_synced && revision == m_synced_revision && motion == m_synced_motion &&
        scene_file == m_synced_file)
        return;
    m_synced = true;
    m_synced_revision = revision;
    m_synced_motion = motion;
    m_synced_file = scene_file;
    const bool sprite = scene.object.shape == ObjectShape::sprite;
    load(scene_file, sprite ? scene.object.sprite : std::string(), "/object/sprite", m_sprite_path,
         m_sprite, m_sprite_error, status, now);
    load(scene_file, scene.reference_image ? scene.reference_image->path : std::string(),
         "/reference_image/path", m_reference_path, m_reference, m_reference_error, status, now);
    if (m_reference && scene.reference_image)
        m_layer =
            reference_layer(*scene.reference_image, {m_reference->rgba.data(), m_reference->width,
                                                     m_reference->height, m_revision});

    if (!motion || scene.object.shape == ObjectShape::ball) return;
    if (motion == m_track_motion && scene.curve == m_track_curve &&
        scene.motion == m_track_timing && scene.object == m_track_object)
        return;
    m_track = make_heading_track(*motion, heading_options(scene.object));
    ++m_track_builds;
    m_track_motion = motion;
    m_track_curve = scene.curve;
    m_track_timing = scene.motion;
    m_track_object = scene.object;
}

const std::vector<float>& SceneLook::angular_speeds(const Motion& motion, int samples) {
    if (m_omega_build == m_track_builds && m_omega.size() == static_cast<std::size_t>(samples))
        return m_omega;
    m_omega.resize(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i) {
        const double t = static_cast<double>(i) / (samples - 1);
        m_omega[static_cast<std::size_t>(i)] =
            static_cast<float>(heading_at(m_track, motion, t).angular_speed);
    }
    m_omega_build = m_track_builds;
    return m_omega;
}

ObjectDrawing SceneLook::object(const Scene& scene, const Motion& motion,
                                const MotionSample& sample) const {
    ImagePixels sprite;
    if (m_sprite) sprite = {m_sprite->rgba.data(), m_sprite->width, m_sprite->height, m_revision};
    return object_drawing(scene.object, m_track, motion, sample, sprite);
}

} // namespace mp
