# Unit tests mirror src/: tests/unit/<module>/ holds the tests of src/<module>/, one
# add_subdirectory per module (localization/ and sensors/ are added by tests/CMakeLists.txt).
foreach(module core config spatial path control robot network physics scenario maps metrics safety sim cli)
  add_subdirectory(${module})
endforeach()
