// The tone view: each pixel in the colours of the tones it blends (tamkit.shading.tone_colours),
// weighted as the shading weights them; paper where no tone has weight.
vec3 hatchToneColour(vec3 wa, vec3 wb, float white)
{
  const vec3 c[7] = HATCH_TONE_COLOURS;
  return white * c[0] + wa.x * c[1] + wa.y * c[2] + wa.z * c[3] + wb.x * c[4] + wb.y * c[5] + wb.z * c[6];
}
