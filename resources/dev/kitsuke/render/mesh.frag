#version 330 core
// Two-sided shading: the front side of a triangle (counter-clockwise on screen) takes uFrontColor,
// the back side uBackColor, each lit with its own side's normal. With uTriangleColors set, colours
// come per triangle from a buffer texture instead (a strain map, say), on both sides. uAlpha is
// below 1 only for marks seen through the body (bones).
in vec3 vPositionView;
in vec3 vNormalView;
uniform vec3 uFrontColor;
uniform vec3 uBackColor;
uniform bool uTriangleColors;
uniform samplerBuffer uTriangleColor;
uniform float uAlpha;
out vec4 fragColor;

const vec3 KEY = normalize(vec3(-0.45, 0.6, 0.65));
const vec3 FILL = normalize(vec3(0.7, 0.1, 0.5));
const vec3 RIM = normalize(vec3(0.0, 0.4, -1.0));

void main() {
    vec3 n = normalize(vNormalView);
    if (!gl_FrontFacing) n = -n;
    vec3 srgb = uTriangleColors ? texelFetch(uTriangleColor, gl_PrimitiveID).rgb
                                : (gl_FrontFacing ? uFrontColor : uBackColor);
    vec3 base = pow(srgb, vec3(2.2));
    vec3 v = normalize(-vPositionView);
    float sky = 0.5 + 0.5 * n.y;
    float diffuse = 0.78 * max(dot(n, KEY), 0.0) + 0.22 * max(dot(n, FILL), 0.0) + 0.10 + 0.08 * sky;
    float specular = 0.12 * pow(max(dot(n, normalize(KEY + v)), 0.0), 32.0);
    float rim = 0.18 * pow(1.0 - max(dot(n, v), 0.0), 3.0) * max(dot(n, RIM) + 0.5, 0.0);
    vec3 linear = base * diffuse + vec3(specular + rim);
    fragColor = vec4(pow(linear, vec3(1.0 / 2.2)), uAlpha);
}
