#version 450
// The viewer's on-screen UI: vertex colour times the font atlas (white glyphs with coverage in alpha).
layout(set = 0, binding = 0) uniform sampler2D fontAtlas;

layout(location = 0) in vec2 inUv;
layout(location = 1) in vec4 inColor;
layout(location = 0) out vec4 outColor;

void main() { outColor = inColor * texture(fontAtlas, inUv); }
