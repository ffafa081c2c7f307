# Numerical stress (issue 12): exact answers against cddlib's GMP mode, invariances that
# must hold exactly, inputs where cddlib's float mode is known to be wrong, and how often
# the verified float path declines on a seeded stress set.
polycone_add_test(test_numerical_stress test_numerical_stress.cpp LIBS polycone_test_support)
