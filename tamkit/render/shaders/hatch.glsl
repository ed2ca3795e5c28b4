// tamkit hatching shader: the "diffuse x 7" weights of the Unity hatching lesson (GUIDE §4).
//
// Each "//@@ STAGE TAG" line starts a block that replaces TAG in VTK's STAGE shader template
// (tamkit/render/glsl.py splices them). A block that repeats its own tag keeps VTK's code there.
// "//@@ NAME" starts a named block that "//@@include NAME" pastes into others.
// Uniforms set from Python (hatchLight, hatchTile, ...) are declared by VTK itself, in
// //VTK::CustomUniforms::Dec; declaring them here would be a compile error.
//
// Defines inserted before the first block, from Python:
//   HATCH_SEED_TABLE      published weights (discontinuous in (5, 6]); else the continuous form
//   HATCH_VERTEX_WEIGHTS  weights per vertex, interpolated; else per fragment
//   HATCH_MESH_UV         the mesh's own texture coordinates; else triplanar in object space
//   HATCH_AUTHORED_MIPS   sample the TAM's own levels from an atlas; else GPU-made mipmaps
//   HATCH_PAD             atlas border width in texels (tamkit.mipatlas.PAD)

//@@ common
// Weights of the six textures for a diffuse term (GUIDE §4); sum(w) <= 1, white gets the rest.
void hatchWeights(float diff, out vec3 w012, out vec3 w345)
{
  float hf = 7.0 * clamp(diff, 0.0, 1.0);
  w012 = vec3(0.0);
  w345 = vec3(0.0);
  if (hf > 6.0) {
  } else if (hf > 5.0) {
#ifdef HATCH_SEED_TABLE
    w012.x = hf - 5.0;
#else
    w012.x = 6.0 - hf;
#endif
  } else if (hf > 4.0) {
    w012.x = hf - 4.0; w012.y = 1.0 - w012.x;
  } else if (hf > 3.0) {
    w012.y = hf - 3.0; w012.z = 1.0 - w012.y;
  } else if (hf > 2.0) {
    w012.z = hf - 2.0; w345.x = 1.0 - w012.z;
  } else if (hf > 1.0) {
    w345.x = hf - 1.0; w345.y = 1.0 - w345.x;
  } else {
    w345.y = hf; w345.z = 1.0 - w345.y;
  }
}

// max(0, n.l) for an unnormalized normal; a zero, NaN or infinite normal gives 0 (darkest tone).
float hatchDiffuse(vec3 n)
{
  float len = length(n);
  float d = dot(n, hatchLight) / len;
  return (len > 1e-30 && !isnan(d) && !isinf(d)) ? max(d, 0.0) : 0.0;
}

//@@ vertex //VTK::Picking::Dec
//VTK::Picking::Dec
out vec3 hatchNormalMC;
out vec3 hatchPosMC;
out vec3 hatchW012;
out vec3 hatchW345;
//@@include common

//@@ vertex //VTK::Normal::Impl
//VTK::Normal::Impl
  hatchNormalMC = normalMC;
  hatchPosMC = vertexMC.xyz;
#ifdef HATCH_VERTEX_WEIGHTS
  hatchWeights(hatchDiffuse(normalMC), hatchW012, hatchW345);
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
//@@include common

// The six tones come packed as Praun packs them: tones 0-2 in the R, G, B of hatchA, tones 3-5
// in hatchB. Neighbouring tones share a texture, so in four of the six bands one fetch per level
// serves both weights.

// One level of three tones, bilinear, at wrapped texture coordinates f in [0, 1).
vec3 hatchLevel(sampler2D s, vec2 f, float level)
{
  float pad = float(HATCH_PAD);
  float n = hatchSize * exp2(-level);
  vec2 origin = level < 0.5 ? vec2(pad)
    : vec2(hatchSize + 3.0 * pad, hatchSize - hatchSize * exp2(1.0 - level) + 2.0 * pad * (level - 1.0) + pad);
  return textureLod(s, (origin + f * n) / hatchAtlasSize, 0.0).rgb;
}

// Three tones at texture coordinates uv, trilinear between the two levels around lod.
vec3 hatchTone(sampler2D s, vec2 uv, float lod)
{
#ifdef HATCH_AUTHORED_MIPS
  vec2 f = fract(uv);
  float l0 = floor(lod);
  float t = lod - l0;
  vec3 v = hatchLevel(s, f, l0);
  return t > 0.0 ? mix(v, hatchLevel(s, f, min(l0 + 1.0, hatchMaxLevel)), t) : v;
#else
  return textureLod(s, uv, lod).rgb;  // the GPU's own mipmaps, trilinear
#endif
}

// Level of detail of a footprint, as the GL specification defines it.
float hatchLod(vec2 dx, vec2 dy)
{
  float rho2 = max(dot(dx, dx), dot(dy, dy)) * hatchSize * hatchSize;
  return clamp(0.5 * log2(max(rho2, 1e-30)), 0.0, hatchMaxLevel);
}

// Sum of w_k * tone_k, fetching only the textures that hold a tone with a non-zero weight.
float hatchBlend(vec3 w012, vec3 w345, vec2 uv, float lod)
{
  float acc = 0.0;
  if (w012.x + w012.y + w012.z > 0.0) acc += dot(w012, hatchTone(hatchA, uv, lod));
  if (w345.x + w345.y + w345.z > 0.0) acc += dot(w345, hatchTone(hatchB, uv, lod));
  return acc;
}

vec3 hatchLevelColour(float lod)
{
  int l = int(floor(lod + 0.5));
  if (l == 0) return vec3(1.0, 0.35, 0.35);
  if (l == 1) return vec3(1.0, 0.7, 0.3);
  if (l == 2) return vec3(0.95, 0.95, 0.3);
  if (l == 3) return vec3(0.4, 0.9, 0.4);
  if (l == 4) return vec3(0.3, 0.85, 0.95);
  if (l == 5) return vec3(0.4, 0.5, 1.0);
  if (l == 6) return vec3(0.75, 0.45, 1.0);
  return vec3(1.0, 0.45, 0.85);
}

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
  if (any(isnan(hatchWa)) || any(isnan(hatchWb))) hatchWeights(0.0, hatchWa, hatchWb);
#else
  hatchWeights(hatchDiffuse(hatchN), hatchWa, hatchWb);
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
  fragOutput0 = vec4(clamp(hatchRGB, 0.0, 1.0), 1.0);
