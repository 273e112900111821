ink_add_subdirs()
