hfdea_add_test(output_plot SOURCES test_plot.c LABELS output)
# The measured-data reader: units to SI (exact on the text), the format, positions.
hfdea_add_test(output_data_read SOURCES test_data_read.c LABELS output input)
# The one JSON writer's style, against the exact text of a document.
hfdea_add_test(output_json SOURCES test_json.c LABELS output)
# The run directory: manifest, clean-up of the previous run, refusals, rank gating.
hfdea_add_test(output_rundir SOURCES test_rundir.c LABELS output)

# The same test under memcheck, with the flags of tests/valgrind; the font
# caches of fontconfig/pango are suppressed (see valgrind.supp).
find_program(VALGRIND_EXECUTABLE valgrind)
if(VALGRIND_EXECUTABLE AND NOT HFDEA_SANITIZE)
  add_test(NAME valgrind_output_plot
    COMMAND ${VALGRIND_EXECUTABLE} --error-exitcode=99 --leak-check=full
            --errors-for-leak-kinds=definite,indirect,possible
            --show-leak-kinds=definite,indirect,possible --quiet
            --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp $<TARGET_FILE:output_plot>
            ${CMAKE_CURRENT_BINARY_DIR}/work/valgrind_output_plot
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(valgrind_output_plot PROPERTIES LABELS "output;valgrind")
endif()


hfdea_add_test(output_csv SOURCES test_csv.c LABELS output)
# A run's closed tables read back from the rows it kept: bit for bit the file's parse.
hfdea_add_test(output_table_readback SOURCES test_table_readback.c LABELS output)
# The plots' pixels: memcairo draws what pngcairo drew, the PNG writer is lossless.
hfdea_add_test(output_plot_pixels SOURCES test_plot_pixels.c LABELS output)
target_link_libraries(output_plot_pixels PRIVATE PkgConfig::PLPLOT PkgConfig::PNG)
# The CSV number format: printf's %.17g byte for byte, read back bit for bit.
hfdea_add_test(output_csv_number SOURCES test_csv_number.c LABELS output)
