blast_add_library(io SOURCES InputNode.cpp YamlReader.cpp TableReader.cpp OutputGrid.cpp OutputLoop.cpp HistoryFile.cpp OutputLock.cpp RestartFile.cpp RunCheckpoint.cpp
                  PUBLIC_DEPS blastfdem::core
                  PRIVATE_DEPS netCDF::netcdf yaml-cpp::yaml-cpp)
