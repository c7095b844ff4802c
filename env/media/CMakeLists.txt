# Media files without a world: PNG images and MP4 videos of RGB pictures, encoded in process by FFmpeg's libraries
# (third_party_notes/ffmpeg.md). The MuJoCo world renders; what encodes its pictures is here, so the world's library
# links no FFmpeg.
rummage_library(media
  png_image.cc
  video_writer.cc)
target_link_libraries(rummage_media PUBLIC rummage::core PRIVATE PkgConfig::FFMPEG fmt::fmt)
