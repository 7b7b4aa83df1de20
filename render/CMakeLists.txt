# render: headless OSMesa rendering, cameras, HUD, MP4/PNG writers. It links only the
# world's descriptions and the models' attitude math for the HUD (no engine, no Bullet,
# no YAML).
quadsim_add_library(render
  camera.cpp frame_clock.cpp rotor_spin.cpp primitives.cpp scene.cpp
  gl_context.cpp gl_objects.cpp shaders.cpp hud.cpp renderer.cpp
  png_writer.cpp mp4_writer.cpp)
target_link_libraries(quadsim_render
  PUBLIC quadsim_world Eigen3::Eigen
  PRIVATE quadsim_models PkgConfig::OSMESA PkgConfig::FFMPEG PkgConfig::PNG PkgConfig::FREETYPE Threads::Threads)
