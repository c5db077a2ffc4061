#version 330 core
// Body and cloth: positions and normals in world space; lighting happens in view space.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vPositionView;
out vec3 vNormalView;

void main() {
    vec4 p = uView * vec4(aPosition, 1.0);
    vPositionView = p.xyz;
    // the view matrix is rigid, so its rotation part also maps normals
    vNormalView = mat3(uView) * aNormal;
    gl_Position = uProjection * p;
}
