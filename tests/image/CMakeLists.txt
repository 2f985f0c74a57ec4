find_package(ZLIB REQUIRED)

# The image library: PNG codec, comparison, atomic writes.
dqanim_add_test(image_test
  SOURCES
    png_test.cpp
    run_deflate_test.cpp
    image_compare_test.cpp
    atomic_file_test.cpp
    output_path_test.cpp
    frame_writer_test.cpp
    text_test.cpp
    allocation_tracker.cpp
  LIBS dqanim::image ZLIB::ZLIB
  LABELS image)

