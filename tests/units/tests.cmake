# Every function in src/ fits on two screens (120 lines) and every source
# file in 600 lines unless it says why at its top (check_unit_sizes.py). The
# checker is also run on a unit made too long here, so that it is seen to
# fail.
add_test(NAME UnitSizes.EveryUnitInSrcFitsItsLimits
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/units/check_unit_sizes.py
                 ${PROJECT_SOURCE_DIR}/src)

set(too_long ${CMAKE_CURRENT_BINARY_DIR}/units/too_long)
string(REPEAT "  ++n;\n" 118 body)
string(REPEAT "// a line\n" 600 filler)
file(WRITE ${too_long}/too_long.cpp
     "// No reason given.\nint f(int n) {\n${body}  return n;\n}\n${filler}")
add_test(NAME UnitSizes.TheCheckerFindsAUnitTooLong
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/units/check_unit_sizes.py ${too_long})
set_tests_properties(UnitSizes.TheCheckerFindsAUnitTooLong PROPERTIES PASS_REGULAR_EXPRESSION
  "too_long.cpp: 7[0-9][0-9] lines, over 600 with no reason.*too_long.cpp:2: f is 121 lines")
