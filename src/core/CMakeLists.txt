target_sources(creepdem_core PRIVATE
  error.cpp
  atomic_file.cpp
  interrupt.cpp
)
