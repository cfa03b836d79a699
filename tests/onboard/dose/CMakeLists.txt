# The source fit on synthetic readings (one source, two, background only, shielded) and the
# shield map's crossing count. The fits take ≈ 1-3 s each.
kestrel_add_gtest(test_dose
    SOURCES test_shield_map.cpp test_source_fit.cpp
    LIBS kestrel::dose
    TIMEOUT 120)
