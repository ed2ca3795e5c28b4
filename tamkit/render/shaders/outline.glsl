// tamkit outline pass: the seed's second pass. Back faces only (the actor culls front faces),
// each vertex pushed out in view space along its normal, with the normal's z flattened to -0.5
// as in the Unity book, by hatchOutlineWidth; filled with the flat hatchOutlineColor.
// Blocks: "//@@ STAGE TAG" replaces TAG in VTK's STAGE shader template (tamkit/render/glsl.py).

//@@ vertex //VTK::PositionVC::Impl
  {
    vec3 outlineN = normalMatrix * normalMC;
    outlineN.z = -0.5;
    float outlineLen = length(outlineN);
    outlineN = (outlineLen > 1e-30 && !isnan(outlineLen)) ? outlineN / outlineLen : vec3(0.0);
    vec3 outlineOffsetVC = outlineN * hatchOutlineWidth;
    // VTK's vertex shader has no view-to-clip matrix: move the vertex in model coordinates instead
    vec4 outlineMC = vertexMC + vec4(inverse(mat3(MCVCMatrix)) * outlineOffsetVC, 0.0);
    vertexVCVSOutput = MCVCMatrix * outlineMC;
    gl_Position = MCDCMatrix * outlineMC;
  }

//@@ fragment //VTK::Light::Impl
  fragOutput0 = vec4(hatchOutlineColor, 1.0);
