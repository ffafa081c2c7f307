# The contact module: contact vectors, wrench directions, friction cones.
polycone_add_test(test_contact_vectors test_contact_vectors.cpp)
