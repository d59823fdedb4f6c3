#include "look_windows.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <vector>

namespace mp {

namespace {

// An ImGui text field over a std::string (ImGui 1.86 without the stdlib helpers).
bool input_path(const char* label, std::string& value) {
    std::array<char, 1024> buffer{};
    std::strncpy(buffer.data(), value.c_str(), buffer.size() - 1);
    const bool entered =
        ImGui::InputText(label, buffer.data(), buffer.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    value = buffer.data();
    return entered;
}

} // namespace

bool draw_object_window(PanelContext& ctx, SceneLook& look, double t, bool* open) {
    // Sized to its content, which grows with the shape (the sprite's path, the heading plot).
    if (!ImGui::Begin("Moving object", open,
                      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return false;
    }
    bool browse = false;
    MovingObject object = ctx.scene.object;
    int shape = static_cast<int>(object.shape);
    const char* shapes[] = {"Ball", "Arrow", "Sprite"};
    if (ImGui::Combo("Shape", &shape, shapes, 3)) {
        object.shape = static_cast<ObjectShape>(shape);
        if (object.shape == ObjectShape::sprite && object.sprite.empty())
            object.sprite = "sprites/plane.png";
        ctx.apply("Object shape", SetObject{object});
    }
    if (object.shape == ObjectShape::sprite) {
        static std::string typed;
        if (!ImGui::IsAnyItemActive() || typed.empty()) typed = object.sprite;
        if (input_path("Sprite (Enter)", typed) && !typed.empty()) {
            object.sprite = typed;
            ctx.apply("Object sprite", SetObject{object});
        }
        browse = ImGui::Button("Browse...##sprite");
        if (!look.sprite_error().empty()) {
            ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24.0f);
            ImGui::TextWrapped("%s (drawn as an arrow)", look.sprite_error().c_str());
            ImGui::PopTextWrapPos();
        }
    }
    float offset = static_cast<float>(object.angle_offset_deg);
    if (ImGui::DragFloat("Angle offset", &offset, 0.5f, -360.0f, 360.0f, "%.1f deg",
                         ImGuiSliderFlags_AlwaysClamp)) {
        object.angle_offset_deg = offset;
        ctx.live("Object angle offset", SetObject{object}, ImGui::IsItemActive());
    } else {
        ctx.end_if_released("Object angle offset");
    }
    int frames = object.corner_turn_frames;
    if (ImGui::SliderInt("Corner turn", &frames, 0, 48, "%d frames",
                         ImGuiSliderFlags_AlwaysClamp)) {
        object.corner_turn_frames = frames;
        ctx.live("Object corner turn", SetObject{object}, ImGui::IsItemActive());
    } else {
        ctx.end_if_released("Object corner turn");
    }
    if (ctx.motion && object.shape != ObjectShape::ball) {
        // The heading's angular speed over the motion, from the same track the canvas draws.
        constexpr int samples = 240;
        const std::vector<float>& omega = look.angular_speeds(*ctx.motion, samples);
        float lo = 0.0f, hi = 0.0f;
        for (const float w : omega) {
            lo = std::min(lo, w);
            hi = std::max(hi, w);
        }
        const double now = heading_at(look.heading(), *ctx.motion, t).angular_speed;
        char overlay[64];
        std::snprintf(overlay, sizeof overlay, "now %.3f rad/s", now);
        ImGui::Text("Angular speed (rad/s), %.2f .. %.2f", lo, hi);
        ImGui::PlotLines("##omega", omega.data(), samples, 0, overlay, lo, hi == lo ? lo + 1 : hi,
                         ImVec2(ImGui::GetFontSize() * 24.0f, 80));
    }
    ImGui::End();
    return browse;
}

bool draw_reference_window(PanelContext& ctx, const SceneLook& look,
                           const std::filesystem::path& scene_file, const ReferenceImageSpec& fresh,
                           bool* open) {
    // Sized to its content: choosing an image adds the placement controls below the path.
    if (!ImGui::Begin("Reference image", open,
                      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return false;
    }
    static std::string typed;
    const auto& current = ctx.scene.reference_image;
    if (!ImGui::IsAnyItemActive() && current) typed = current->path;
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 26.0f);
    ImGui::TextWrapped(
        "A PNG or JPEG under the path; its path is kept relative to the scene file.");
    if (input_path("File (Enter)", typed) && !typed.empty()) {
        ReferenceImageSpec spec = current.value_or(fresh);
        // A path typed relative to the working directory is stored relative to the scene file.
        std::error_code ec;
        const std::filesystem::path p(typed);
        spec.path = p.is_relative() && std::filesystem::exists(p, ec)
                        ? relative_to_scene(scene_file, p)
                        : typed;
        ctx.apply("Reference image", SetReferenceImage{spec});
    }
    const bool browse = ImGui::Button("Browse...##reference");
    if (!look.reference_error().empty()) ImGui::TextWrapped("%s", look.reference_error().c_str());
    ImGui::PopTextWrapPos();
    if (current) {
        ReferenceImageSpec spec = *current;
        float opacity = static_cast<float>(spec.opacity);
        if (ImGui::SliderFloat("Opacity", &opacity, 0.0f, 1.0f, "%.2f",
                               ImGuiSliderFlags_AlwaysClamp)) {
            spec.opacity = opacity;
            ctx.live("Reference opacity", SetReferenceImage{spec}, ImGui::IsItemActive());
        } else {
            ctx.end_if_released("Reference opacity");
        }
        double origin[2] = {spec.origin.x, spec.origin.y};
        if (ImGui::DragScalarN("Lower-left", ImGuiDataType_Double, origin, 2, 1.0f)) {
            spec.origin = {origin[0], origin[1]};
            ctx.live("Reference place", SetReferenceImage{spec}, ImGui::IsItemActive());
        } else {
            ctx.end_if_released("Reference place");
        }
        double width = spec.width;
        const double min_width = 1e-3, max_width = 1e9;
        if (ImGui::DragScalar("Width", ImGuiDataType_Double, &width, 1.0f, &min_width, &max_width,
                              "%.2f units", ImGuiSliderFlags_AlwaysClamp)) {
            spec.width = width;
            ctx.live("Reference width", SetReferenceImage{spec}, ImGui::IsItemActive());
        } else {
            ctx.end_if_released("Reference width");
        }
        if (ImGui::Button("Remove")) ctx.apply("Remove reference image", SetReferenceImage{});
    }
    ImGui::End();
    return browse;
}

} // namespace mp
