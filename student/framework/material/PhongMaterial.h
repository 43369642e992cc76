// The Phong reflection model, lit by the scene's point lights with shadows.
#pragma once

#include <memory>

#include "material/Material.h"
#include "material/Texture.h"

class PhongMaterial : public Material
{
public:
    PhongMaterial(const vec3 &ambient, const vec3 &diffuse, const vec3 &specular, Real shininess)
        : m_Ambient(ambient), m_Diffuse(diffuse), m_Specular(specular), m_Shininess(shininess)
    {}

    // ambient * (scene ambient light)
    //   + sum over lights not in shadow: intensity * (kd * max(0, n.l) + ks * max(0, r.v)^shininess)
    vec3 shade(const Ray &r, const HitRecord &rec, const RecursiveRayTracer &tracer, int depth) const override;

    vec3 m_Ambient, m_Diffuse, m_Specular;
    Real m_Shininess;

protected:
    // The diffuse colour at a hit; the textured material looks it up in its texture.
    virtual vec3 diffuseAt(const HitRecord &) const { return m_Diffuse; }
};

// Phong with the diffuse colour m_Diffuse * texture(u, v).
class TexturedPhongMaterial : public PhongMaterial
{
public:
    TexturedPhongMaterial(const vec3 &ambient, const vec3 &diffuse, const vec3 &specular, Real shininess,
                          std::shared_ptr<const Texture> texture)
        : PhongMaterial(ambient, diffuse, specular, shininess), m_pTexture(std::move(texture))
    {}

    std::shared_ptr<const Texture> m_pTexture;

protected:
    vec3 diffuseAt(const HitRecord &rec) const override;
};
