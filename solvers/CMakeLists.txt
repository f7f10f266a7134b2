# NLP-backend plugins (and, later, time integrators).
add_subdirectory(ipopt)
add_subdirectory(nlopt)
