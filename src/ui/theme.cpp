#include "theme.hpp"

#include <filesystem>
#include <system_error>

namespace mp {

void apply_dark_theme(float ui_scale) {
    ImGui::StyleColorsDark();
    ImGuiStyle& s = ImGui::GetStyle();
    s.WindowRounding = 0.0f;
    s.ChildRounding = 4.0f;
    s.FrameRounding = 4.0f;
    s.PopupRounding = 6.0f;
    s.GrabRounding = 4.0f;
    s.TabRounding = 4.0f;
    s.ScrollbarRounding = 6.0f;
    s.WindowBorderSize = 0.0f;
    s.FrameBorderSize = 0.0f;
    s.PopupBorderSize = 1.0f;
    s.WindowPadding = ImVec2(12, 10);
    s.FramePadding = ImVec2(8, 4);
    s.ItemSpacing = ImVec2(8, 6);
    s.ItemInnerSpacing = ImVec2(6, 4);
    s.IndentSpacing = 14.0f;
    s.GrabMinSize = 10.0f;
    s.ScrollbarSize = 12.0f;
    s.WindowTitleAlign = ImVec2(0.0f, 0.5f);

    ImVec4* c = s.Colors;
    const ImVec4 bg{0.105f, 0.110f, 0.125f, 1.0f};
    const ImVec4 panel{0.135f, 0.142f, 0.160f, 1.0f};
    const ImVec4 frame{0.190f, 0.200f, 0.225f, 1.0f};
    const ImVec4 frame_hover{0.240f, 0.252f, 0.285f, 1.0f};
    const ImVec4 frame_active{0.280f, 0.295f, 0.335f, 1.0f};
    const ImVec4 accent = theme::accent;
    const ImVec4 accent_dim{accent.x, accent.y, accent.z, 0.55f};
    c[ImGuiCol_Text] = ImVec4(0.90f, 0.91f, 0.93f, 1.0f);
    c[ImGuiCol_TextDisabled] = ImVec4(0.50f, 0.52f, 0.56f, 1.0f);
    c[ImGuiCol_WindowBg] = panel;
    c[ImGuiCol_ChildBg] = ImVec4(0, 0, 0, 0);
    c[ImGuiCol_PopupBg] = ImVec4(0.150f, 0.158f, 0.178f, 0.98f);
    c[ImGuiCol_Border] = ImVec4(0.26f, 0.27f, 0.31f, 1.0f);
    c[ImGuiCol_FrameBg] = frame;
    c[ImGuiCol_FrameBgHovered] = frame_hover;
    c[ImGuiCol_FrameBgActive] = frame_active;
    c[ImGuiCol_TitleBg] = bg;
    c[ImGuiCol_TitleBgActive] = bg;
    c[ImGuiCol_MenuBarBg] = bg;
    c[ImGuiCol_ScrollbarBg] = ImVec4(0, 0, 0, 0);
    c[ImGuiCol_CheckMark] = accent;
    c[ImGuiCol_SliderGrab] = accent_dim;
    c[ImGuiCol_SliderGrabActive] = accent;
    c[ImGuiCol_Button] = frame;
    c[ImGuiCol_ButtonHovered] = frame_hover;
    c[ImGuiCol_ButtonActive] = accent_dim;
    c[ImGuiCol_Header] = ImVec4(accent.x, accent.y, accent.z, 0.30f);
    c[ImGuiCol_HeaderHovered] = ImVec4(accent.x, accent.y, accent.z, 0.42f);
    c[ImGuiCol_HeaderActive] = accent_dim;
    c[ImGuiCol_Separator] = ImVec4(0.24f, 0.25f, 0.29f, 1.0f);
    c[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.55f);
    s.ScaleAllSizes(ui_scale);
}

void load_ui_font(float pixel_size, float rasterize_scale) {
    ImGuiIO& io = ImGui::GetIO();
    // The system's DejaVu Sans (Debian's fonts-dejavu-core, pulled in by the X stack); nothing is
    // bundled, so a machine without it falls back to the built-in bitmap font.
    const char* candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                "/usr/share/fonts/TTF/DejaVuSans.ttf"};
    for (const char* path : candidates) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) continue;
        ImFontConfig cfg;
        cfg.OversampleH = 2;
        cfg.OversampleV = 1;
        static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0391, 0x03C9, 0x2010, 0x2212, 0};
        if (io.Fonts->AddFontFromFileTTF(path, pixel_size * rasterize_scale, &cfg, ranges)) {
            io.FontGlobalScale = 1.0f / rasterize_scale;
            return;
        }
    }
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f * rasterize_scale;
    io.Fonts->AddFontDefault(&cfg);
    io.FontGlobalScale = 1.0f / rasterize_scale;
}

} // namespace mp
