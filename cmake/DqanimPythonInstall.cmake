# Installs the Python package where Debian's python3 finds it (`tools/dqanim install [PREFIX]`):
# for a PREFIX that is the user base (~/.local) the user site-packages,
# PREFIX/lib/python3.X/site-packages; for any other PREFIX, PREFIX/lib/python3/dist-packages (the
# folder Debian's python3 reads under /usr and /usr/local). The prefix is known only at install
# time (cmake --install --prefix), so the choice is made then; the folder is printed.

function(dqanim_install_python_package target files)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c "import site; print(site.getuserbase()); print(site.getusersitepackages())"
    OUTPUT_VARIABLE user_site OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" user_site "${user_site}")
  list(GET user_site 0 user_base)
  list(GET user_site 1 user_packages)
  file(RELATIVE_PATH user_packages_relative "${user_base}" "${user_packages}")
  set(sources "")
  foreach(file IN LISTS files)
    list(APPEND sources "${CMAKE_CURRENT_SOURCE_DIR}/dqanim/${file}")
  endforeach()
  install(CODE "
    set(prefix \"\${CMAKE_INSTALL_PREFIX}\")
    get_filename_component(prefix \"\${prefix}\" ABSOLUTE)
    if(prefix STREQUAL \"${user_base}\")
      set(site \"\${prefix}/${user_packages_relative}\")
    else()
      set(site \"\${prefix}/lib/python3/dist-packages\")
    endif()
    file(INSTALL ${sources} \"$<TARGET_FILE:${target}>\" DESTINATION \"\${site}/dqanim\")
    file(WRITE \"\${site}/dqanim/_config.py\"
         \"# Written by the install: the dqanim executable of this prefix.\\nDQANIM_EXECUTABLE = \\\"\${prefix}/${CMAKE_INSTALL_BINDIR}/dqanim\\\"\\n\")
    file(WRITE \"${CMAKE_BINARY_DIR}/python-install-dir.txt\" \"\${site}\\n\")
    message(STATUS \"dqanim Python package: \${site}/dqanim\")
  ")
endfunction()
