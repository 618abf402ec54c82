# Makes OUTPUT.gz, the man page of PROGRAM, with help2man from its --help and --version and the
# extra sections in INCLUDE; compressed without a timestamp (Debian's rule). help2man takes the
# page's date from SOURCE_DATE_EPOCH when it is set (reproducible packages).
execute_process(
    COMMAND ${HELP2MAN} --no-info --section=1 --include=${INCLUDE} --output=${OUTPUT} ${PROGRAM}
    RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man failed for ${PROGRAM}: ${rc}")
endif()
execute_process(COMMAND gzip -9nf ${OUTPUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip failed for ${OUTPUT}: ${rc}")
endif()
