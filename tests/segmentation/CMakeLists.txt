valvesph_add_test(NAME test_phantom LABEL unit SOURCES test_phantom.cpp LIBS valvesph_phantom)
valvesph_add_test(NAME test_seg_real_data LABEL validation SOURCES test_seg_real_data.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_segment_stage LABEL integration SOURCES test_segment_stage.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_segment_real_cases LABEL integration SOURCES test_segment_real_cases.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
find_package(ZLIB REQUIRED)
valvesph_add_test(NAME test_segment_bad_input LABEL integration SOURCES test_segment_bad_input.cpp
                  LIBS valvesph_segmentation ZLIB::ZLIB TIMEOUT 120)
valvesph_add_test(NAME test_image_header LABEL unit SOURCES test_image_header.cpp
                  LIBS valvesph_segmentation ZLIB::ZLIB)
valvesph_add_test(NAME test_seg_geometry LABEL unit SOURCES test_seg_geometry.cpp
                  LIBS valvesph_segmentation)
valvesph_add_test(NAME bench_segment_ct LABEL bench SOURCES bench_segment_ct.cpp
                  LIBS valvesph_segmentation TIMEOUT 600)
valvesph_add_test(NAME test_segment_caps LABEL integration SOURCES test_segment_caps.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_lumen_regions LABEL integration SOURCES test_lumen_regions.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_label_formats LABEL integration SOURCES test_label_formats.cpp
                  LIBS valvesph_segmentation ZLIB::ZLIB TIMEOUT 120)
valvesph_add_test(NAME test_mitral_surfaces LABEL integration SOURCES test_mitral_surfaces.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_segment_phantom_geometry LABEL validation SOURCES test_segment_phantom_geometry.cpp LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_aorta_labels LABEL integration SOURCES test_aorta_labels.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_simvascular_model LABEL integration SOURCES test_simvascular_model.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_mitral_noisy_labels LABEL validation SOURCES test_mitral_noisy_labels.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
valvesph_add_test(NAME test_centreline LABEL integration SOURCES test_centreline.cpp
                  LIBS valvesph_segmentation TIMEOUT 120)
