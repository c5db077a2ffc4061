#version 330 core
// Lines, points and wireframes: one colour per vertex (or uColor for all), pulled toward the camera by uDepthBias
// (world units) so that marks lying on a surface are not hidden by it.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
uniform mat4 uView;
uniform mat4 uProjection;
uniform float uDepthBias;
uniform float uPointSize;
uniform bool uVertexColors;
uniform vec4 uColor;
out vec4 vColor;

void main() {
    vec4 p = uView * vec4(aPosition, 1.0);
    float d = length(p.xyz);
    if (d > 0.0) p.xyz *= max(0.0, d - uDepthBias) / d;
    gl_Position = uProjection * p;
    gl_PointSize = uPointSize;
    vColor = uVertexColors ? aColor : uColor;
}
