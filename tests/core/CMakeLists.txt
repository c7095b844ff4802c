# core/: the JSON reader, atomic files, the generator, enum name tables.
rummage_test_program(rummage_core_tests
  json_io_test.cc
  atomic_file_test.cc
  random_test.cc
  enum_names_test.cc
  data_paths_test.cc
  task_id_test.cc)
