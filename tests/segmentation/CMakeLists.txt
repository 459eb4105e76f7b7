valvesph_add_test(NAME test_phantom LABEL unit SOURCES test_phantom.cpp LIBS valvesph_phantom)
