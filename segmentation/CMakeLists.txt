valvesph_find_itk()
add_subdirectory(phantom)
