#version 330 core
// uRoundPoints cuts square point sprites into discs.
in vec4 vColor;
uniform bool uRoundPoints;
out vec4 fragColor;

void main() {
    if (uRoundPoints) {
        vec2 d = gl_PointCoord * 2.0 - 1.0;
        if (dot(d, d) > 1.0) discard;
    }
    fragColor = vColor;
}
