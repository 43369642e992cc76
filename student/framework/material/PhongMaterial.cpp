#include "material/PhongMaterial.h"

#include <cmath>

#include "render/RecursiveRayTracer.h"

vec3 PhongMaterial::shade(const Ray &r, const HitRecord &rec, const RecursiveRayTracer &tracer, int) const
{
    const Scene &scene = tracer.scene();
    const vec3 v = -glm::normalize(r.m_Direction); // towards the viewer
    vec3 n = rec.m_Normal;
    if (glm::dot(n, v) < 0) // seen from the back: light the side that faces the viewer
        n = -n;

    const vec3 kd = diffuseAt(rec);
    vec3 color = m_Ambient * scene.m_AmbientLight;
    for (const PointLight &light : scene.m_Lights) {
        const vec3 toLight = light.m_Position - rec.m_HitPos;
        const vec3 l = glm::normalize(toLight);
        const Real nl = glm::dot(n, l);
        if (nl <= 0 || tracer.inShadow(rec.m_HitPos, light.m_Position))
            continue;
        const vec3 reflected = 2 * nl * n - l;
        const Real rv = std::max(Real(0), glm::dot(reflected, v));
        color += light.m_Intensity * (kd * nl + m_Specular * std::pow(rv, m_Shininess));
    }
    return color;
}

vec3 TexturedPhongMaterial::diffuseAt(const HitRecord &rec) const
{
    return m_Diffuse * m_pTexture->sample(rec.m_Texcoord);
}
