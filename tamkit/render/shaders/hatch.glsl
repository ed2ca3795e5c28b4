// tamkit hatching shader for VTK: the "diffuse x 7" weights of the Unity hatching lesson
// (docs/shading.md), the TAM's own mip levels from an atlas, triplanar or mesh UVs.
//
// Each "//@@ STAGE TAG" line starts a block that replaces TAG in VTK's STAGE shader template
// (tamkit/render/glsl.py splices them). A block that repeats its own tag keeps VTK's code there.
// "#include <NAME>" pastes the chunk tamkit/shading/glsl/NAME.glsl (tamkit.shading.chunks).
// Uniforms set from Python (hatchLight, hatchTile, ...) are declared by VTK itself, in
// //VTK::CustomUniforms::Dec; declaring them here would be a compile error.
//
// Defines inserted before the first block, from Python:
//   HATCH_SEED_TABLE      true: published weights (discontinuous in (5, 6]); false: the continuous form
//   HATCH_VERTEX_WEIGHTS  weights per vertex, interpolated; else per fragment
//   HATCH_MESH_UV         the mesh's own texture coordinates; else triplanar in object space
//   HATCH_AUTHORED_MIPS   sample the TAM's own levels from an atlas; else GPU-made mipmaps
//   HATCH_PAD             atlas border width in texels (tamkit.shading.mipatlas.PAD)
//   HATCH_TONE_COLOURS    vec3[7]: paper and the six tones' colours for the tone view
//   HATCH_LINEAR          the linear pipeline: the textures are sRGB (decoded before filtering), the
//                         tones, white and tint are blended in linear light, encoded once at the output

//@@ vertex //VTK::Picking::Dec
//VTK::Picking::Dec
out vec3 hatchNormalMC;
out vec3 hatchPosMC;
out vec3 hatchW012;
out vec3 hatchW345;
#include <hatch_weights>
#include <hatch_diffuse>

//@@ vertex //VTK::Normal::Impl
//VTK::Normal::Impl
  hatchNormalMC = normalMC;
  hatchPosMC = vertexMC.xyz;
#ifdef HATCH_VERTEX_WEIGHTS
  hatchWeights(hatchDiffuse(normalMC, hatchLight), HATCH_SEED_TABLE, hatchW012, hatchW345);
#else
  hatchW012 = vec3(0.0);
  hatchW345 = vec3(0.0);
#endif

//@@ fragment //VTK::Picking::Dec
//VTK::Picking::Dec
in vec3 hatchNormalMC;
in vec3 hatchPosMC;
in vec3 hatchW012;
in vec3 hatchW345;
#include <hatch_weights>
#include <hatch_diffuse>
#include <hatch_atlas>
#include <hatch_mip_colours>
#include <hatch_tone_colours>
#include <srgb>

//@@ fragment //VTK::TCoord::Impl

//@@ fragment //VTK::Light::Impl
  // Everything that needs derivatives is evaluated here, in uniform control flow.
  vec3 hatchN = hatchNormalMC;
  vec3 hatchFacet = cross(dFdx(hatchPosMC), dFdy(hatchPosMC));
  float hatchLen = length(hatchN);
  if (!(hatchLen > 1e-30) || isnan(hatchLen) || isinf(hatchLen)) {
    hatchN = hatchFacet;  // degenerate vertex normal: use the triangle's own
  }
  vec3 hatchWa, hatchWb;
#ifdef HATCH_VERTEX_WEIGHTS
  hatchWa = hatchW012;
  hatchWb = hatchW345;
  if (any(isnan(hatchWa)) || any(isnan(hatchWb))) hatchWeights(0.0, HATCH_SEED_TABLE, hatchWa, hatchWb);
#else
  hatchWeights(hatchDiffuse(hatchN, hatchLight), HATCH_SEED_TABLE, hatchWa, hatchWb);
#endif
  float hatchWhite = 1.0 - (dot(hatchWa, vec3(1.0)) + dot(hatchWb, vec3(1.0)));
  float hatchShade;
  float hatchLodShown;
#ifdef HATCH_MESH_UV
  vec2 hatchUV = tcoordVCVSOutput * hatchTile;
  hatchLodShown = hatchLod(dFdx(hatchUV), dFdy(hatchUV));
  hatchShade = hatchBlend(hatchWa, hatchWb, hatchUV, hatchLodShown) + hatchWhite;
#else
  // triplanar: project on the three object-space planes, blend by the normal
  vec3 hatchP = hatchPosMC * hatchTile;
  vec2 hatchUVx = hatchP.yz, hatchUVy = hatchP.xz, hatchUVz = hatchP.xy;
  float hatchLx = hatchLod(dFdx(hatchUVx), dFdy(hatchUVx));
  float hatchLy = hatchLod(dFdx(hatchUVy), dFdy(hatchUVy));
  float hatchLz = hatchLod(dFdx(hatchUVz), dFdy(hatchUVz));
  vec3 hatchB = pow(abs(normalize(hatchN + vec3(1e-30))), vec3(4.0));
  hatchB *= step(vec3(0.01), hatchB);  // planes that barely count are not sampled at all
  hatchB /= hatchB.x + hatchB.y + hatchB.z;
  hatchShade = hatchWhite;
  if (hatchB.x > 0.0) hatchShade += hatchB.x * hatchBlend(hatchWa, hatchWb, hatchUVx, hatchLx);
  if (hatchB.y > 0.0) hatchShade += hatchB.y * hatchBlend(hatchWa, hatchWb, hatchUVy, hatchLy);
  if (hatchB.z > 0.0) hatchShade += hatchB.z * hatchBlend(hatchWa, hatchWb, hatchUVz, hatchLz);
  hatchLodShown = dot(hatchB, vec3(hatchLx, hatchLy, hatchLz));
#endif
  vec3 hatchRGB = hatchShade * hatchTint;
  if (hatchMipView == 1) hatchRGB *= hatchLevelColour(hatchLodShown);
#ifdef HATCH_LINEAR
  hatchRGB = hatchLinearToSrgb(clamp(hatchRGB, 0.0, 1.0));  // encoded once, at the output
#endif
  if (hatchToneView == 1) hatchRGB = hatchToneColour(hatchWa, hatchWb, hatchWhite);  // display colours
  fragOutput0 = vec4(clamp(hatchRGB, 0.0, 1.0), 1.0);
