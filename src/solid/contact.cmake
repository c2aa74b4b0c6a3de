# Contact, broad phase and fragments (owned by the contact implementer); included by
# src/solid/CMakeLists.txt. Paths are relative to src/solid.
set(BLAST_SOLID_CONTACT_SOURCES ContactModel.cpp ContactPairing.cpp ContactSearch.cpp ContactStiffness.cpp ContactModelRestart.cpp SpatialGrid.cpp Fragments.cpp)
