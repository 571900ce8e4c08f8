#version 330 core
// Cell boundaries and wireframe, nudged toward the eye, faded where they lie
// only a few pixels apart (see kFadeFullPixels in render/scene.h).
layout(location = 0) in vec3 position;

uniform mat4 view;
uniform mat4 projection;
uniform float eye_offset;
uniform float spacing;          // world units between neighbouring lines; 0: never faded
uniform float pixels_per_unit;  // on screen at distance 1 from the eye
uniform vec2 fade_pixels;       // (gone, full)

out float v_alpha;

void main() {
    vec4 p = view * vec4(position, 1.0);
    float apart = spacing * pixels_per_unit / max(-p.z, 1e-9);
    v_alpha = spacing > 0.0 ? smoothstep(fade_pixels.x, fade_pixels.y, apart) : 1.0;
    p.xyz += normalize(-p.xyz) * eye_offset;
    gl_Position = projection * p;
}
