// Where a renderer put the glyphs of its last scene in its atlas texture, and that texture:
// what `glyphscope export` reads back so that it writes exactly what draw() samples.
// It builds, uploads and draws nothing.
#pragma once
#include <epoxy/gl.h>

#include <cstdint>
#include <map>

#include "glyph_atlas.h"

namespace gs {

struct AtlasTexture {
    GLuint texture = 0;         // the texture draw() samples (level 0; 0 = none yet)
    GLenum internalFormat = 0;  // GL_R8, GL_RGBA8, GL_R16, GL_RG16 or GL_RGBA16
    int width = 0, height = 0;  // texels
    std::map<uint32_t, AtlasRect> rects;  // glyph index → its texels; y counts rows as uploaded (row 0 first)
};

}  // namespace gs
