# Fails when any C++ source under include/, src/, tests/ or bench/ differs from clang-format's
# output (one clang-format call for all files; its messages name each file and line).
file(GLOB_RECURSE sources ${ROOT}/include/*.hpp ${ROOT}/src/*.cpp ${ROOT}/src/*.hpp
     ${ROOT}/tests/*.cpp ${ROOT}/tests/*.hpp ${ROOT}/bench/*.cpp ${ROOT}/bench/*.hpp)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${sources}
                RESULT_VARIABLE rc ERROR_VARIABLE messages)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "Not formatted (run clang-format -i on these files):\n${messages}")
endif()
