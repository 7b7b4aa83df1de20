# render: headless OSMesa rendering, cameras, HUD, MP4/PNG writers.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

add_library(render
  camera.cpp camera_preset.cpp frame_clock.cpp rotor_spin.cpp primitives.cpp scene.cpp
  gl_context.cpp gl_objects.cpp shaders.cpp hud.cpp renderer.cpp
  pending_file.cpp png_writer.cpp mp4_writer.cpp)
target_include_directories(render PUBLIC ${QUADSIM_ROOT})
target_link_libraries(render
  PUBLIC engine models Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::FFMPEG PkgConfig::PNG PkgConfig::FREETYPE yaml-cpp Threads::Threads)
