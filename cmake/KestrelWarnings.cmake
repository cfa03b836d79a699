# kestrel_warnings(target): our own code is built with strict warnings; KESTREL_WERROR (ON in the
# `ci` preset) turns them into errors. Third-party headers are included as SYSTEM by their targets.
option(KESTREL_WERROR "Treat warnings as errors on Kestrel's own code" OFF)

function(kestrel_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(KESTREL_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()
