# ASan + UBSan for the whole build when DELTALAB_SANITIZE is on (preset "asan"): global compile
# and link options rather than a target to link, so nothing can be left uninstrumented.
if(DELTALAB_SANITIZE)
    # -fno-sanitize=enum: Qt's inline QModbusPdu::isException() loads an exception function code
    # (0x80 | fc) from its FunctionCode enum, which UBSan reports as an invalid enum value inside
    # Qt's own header; every other UBSan check stays on and fatal.
    set(_deltalab_san -fsanitize=address,undefined -fno-sanitize=enum -fno-omit-frame-pointer
        -fno-sanitize-recover=undefined)
    # Applied globally so that every object, including test and third-party glue, is instrumented.
    add_compile_options(${_deltalab_san})
    add_link_options(${_deltalab_san})
endif()
