// One colour per drone, shared by the generated MJCF (src/model/), the renderer (src/record/) and
// the bench's figures (src/experiment/figures.cpp), so a drone looks the same in
// `mujoco-simulate`, in swarmsim's videos and in the plots. Chosen to stand out on the green ground
// and the pale sky of the renderer; drone 6's dark violet stands out on both by its lightness too
// (as rendered, contrast ratio about 15 against the sky and 3 against the ground).
#pragma once

namespace swarmsim {

struct DroneColour {
  float r, g, b;  // In [0, 1].
};

// Drone i's colour (the palette repeats after 8 drones).
inline DroneColour drone_palette(int drone) {
  static const DroneColour palette[8] = {
      {1.00f, 0.55f, 0.00f}, {0.10f, 0.80f, 1.00f}, {1.00f, 0.25f, 0.80f}, {1.00f, 0.95f, 0.15f},
      {0.45f, 1.00f, 0.25f}, {0.36f, 0.00f, 0.52f}, {1.00f, 1.00f, 1.00f}, {0.25f, 0.45f, 1.00f}};
  return palette[((drone % 8) + 8) % 8];
}

}  // namespace swarmsim
