# kestrel_warnings(target): our own code is built with strict warnings; KESTREL_WERROR (ON in the
# `ci` preset) turns them into errors. Third-party headers are included as SYSTEM by their targets.
option(KESTREL_WERROR "Treat warnings as errors on Kestrel's own code" OFF)

function(kestrel_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(KESTREL_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(KESTREL_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        # GCC's instrumentation makes -Wmaybe-uninitialized report false positives (its manual
        # says so under -fsanitize): at -O1 it flags libstdc++'s own std::regex internals. The
        # release builds keep the warning; the sanitizer itself checks what it was for.
        target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
endfunction()
