blast_add_library(io SOURCES InputNode.cpp HistoryFile.cpp OutputLock.cpp RestartFile.cpp RunCheckpoint.cpp
                  PUBLIC_DEPS blastfdem::core yaml-cpp::yaml-cpp
                  PRIVATE_DEPS netCDF::netcdf)
