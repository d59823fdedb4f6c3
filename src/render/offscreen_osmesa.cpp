// Placeholder until the offscreen context lands.
