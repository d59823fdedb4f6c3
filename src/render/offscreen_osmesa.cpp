#include "offscreen_osmesa.hpp"

#include "gl_loader.hpp"

// glad first: it stands in for <GL/gl.h>, which <GL/osmesa.h> would otherwise pull in.
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <cstring>
#include <string>

namespace mp {

struct OffscreenContext::Impl {
    OSMesaContext context = nullptr;
    int width = 0, height = 0;
    // OSMesa renders into memory we own; rows are bottom-up (OSMESA_Y_UP, the default).
    std::vector<std::uint8_t> buffer;

    ~Impl() {
        if (!context) return;
        if (OSMesaGetCurrentContext() == context)
            OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(context);
    }
};

Expected<std::unique_ptr<OffscreenContext>> OffscreenContext::create(int width, int height) {
    if (width < 1 || height < 1 || width > max_size || height > max_size)
        return Error{"", "",
                     "offscreen context size must be 1.." + std::to_string(max_size) + " x 1.." +
                         std::to_string(max_size) + " pixels, got " + std::to_string(width) + "x" +
                         std::to_string(height)};
    auto impl = std::make_unique<Impl>();
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!impl->context)
        return Error{"", "",
                     "OSMesa could not create an OpenGL 3.3 core-profile context "
                     "(needs Mesa's OSMesa built with a core-profile driver, e.g. llvmpipe)"};
    impl->width = width;
    impl->height = height;
    try {
        impl->buffer.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    } catch (const std::bad_alloc&) {
        return Error{"", "",
                     "out of memory for a " + std::to_string(width) + "x" + std::to_string(height) +
                         " offscreen buffer"};
    }
    std::unique_ptr<OffscreenContext> ctx(new OffscreenContext());
    ctx->m_impl = std::move(impl);
    if (!ctx->make_current())
        return Error{"", "", "OSMesa could not make the offscreen context current or load GL 3.3"};
    return ctx;
}

OffscreenContext::~OffscreenContext() = default;

int OffscreenContext::width() const {
    return m_impl->width;
}
int OffscreenContext::height() const {
    return m_impl->height;
}

bool OffscreenContext::make_current() {
    Impl& m = *m_impl;
    if (!OSMesaMakeCurrent(m.context, m.buffer.data(), GL_UNSIGNED_BYTE, m.width, m.height))
        return false;
    // OSMesaGetProcAddress returns void (*)(), the loader's GlProc.
    return load_gl(&OSMesaGetProcAddress);
}

void OffscreenContext::read_rgba(std::vector<std::uint8_t>& out) const {
    const Impl& m = *m_impl;
    glFinish();
    const std::size_t row = static_cast<std::size_t>(m.width) * 4;
    out.resize(row * static_cast<std::size_t>(m.height));
    for (int y = 0; y < m.height; ++y)
        std::memcpy(out.data() + row * static_cast<std::size_t>(y),
                    m.buffer.data() + row * static_cast<std::size_t>(m.height - 1 - y), row);
}

std::vector<std::uint8_t> OffscreenContext::read_rgba() const {
    std::vector<std::uint8_t> out;
    read_rgba(out);
    return out;
}

} // namespace mp
