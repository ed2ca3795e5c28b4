"""Export format names (plain data: the command line lists them without loading numpy)."""

#: Export formats and what each writes.
FORMATS: dict[str, str] = {
    "dds": "one .dds per tone, DX10 R8_UNORM, full mip chain",
    "dds-l8": "one .dds per tone, legacy 8-bit luminance, full mip chain",
    "dds-bgra8": "one .dds per tone, legacy 32-bit BGRA (three.js DDSLoader), full mip chain",
    "dds-array": "one DX10 R8_UNORM .dds texture array, a layer per tone (Godot 4 Texture2DArray)",
    "ktx2": "one .ktx2 per tone, VK_FORMAT_R8_UNORM, full mip chain",
    "ktx2-rgba8": "one .ktx2 per tone, VK_FORMAT_R8G8B8A8_UNORM, full mip chain",
    "packed": "Praun's layout: tones 0-2 in R, G, B of texture a, 3-5 of texture b; PNG per level, DDS and KTX2",
    "png": "every level as PNG, named hatch_{tone}_mip{level}.png",
    "unity": "ShaderLab shader reproducing the seed, with the continuous fix (a toggle restores the published table)",
    "godot": "Godot 4 .gdshader files: six samplers, or the texture array",
    "threejs": "a self-contained three.js page rendering the KTX2 textures with their levels",
}
