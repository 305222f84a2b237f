# Processor-in-the-loop on a Cortex-M4F: the runtime core with the generated
# gains (../CMakeLists.txt) as bare-metal firmware for QEMU's mps2-an386
# (an386.ld, startup.cpp), run closed loop by the host harness
# (../pil/pil_harness.cpp, qemu_link.hpp) in qemu-system-arm with semihosting.
find_program(QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)

# -ffp-contract=off: FPv4-SP has a fused multiply-add (VFMA.F32), which GCC
# may contract a*b + c into under -std=gnu++NN; the PIL's bit-exact check
# against the host (which does not fuse) needs every product rounded. ISO
# -std=c++14 (in ${strict}) already means off, and GCC 12 finds nothing to
# fuse in today's core even with =fast; the flag keeps it so whatever the
# flags or the core become.
set(m4f_fw_flags -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 ${strict} -ffp-contract=off
    -ffunction-sections -fdata-sections -nostartfiles --specs=nosys.specs
    -T ${CMAKE_CURRENT_SOURCE_DIR}/an386.ld -Wl,--gc-sections ${inc} -I${gen} -I${CMAKE_CURRENT_SOURCE_DIR})
set(m4f_sources ${CMAKE_CURRENT_SOURCE_DIR}/pil_firmware.cpp ${CMAKE_CURRENT_SOURCE_DIR}/startup.cpp)
set(m4f_fw)
# One firmware image: the gains header HDR, its namespace NS.
function(add_m4f_firmware plant hdr ns)
  get_filename_component(hname ${hdr} NAME)
  set(elf ${CMAKE_CURRENT_BINARY_DIR}/pil_m4f_${plant}.elf)
  add_custom_command(OUTPUT ${elf}
    COMMAND ${ARM_GXX} ${m4f_fw_flags} -DADRC_PIL_GAINS="${hname}" -DADRC_PIL_NS=${ns} ${m4f_sources} -o ${elf}
    COMMAND ${ARM_SIZE} ${elf}
    DEPENDS ${m4f_sources} ${CMAKE_CURRENT_SOURCE_DIR}/semihosting.hpp ${CMAKE_CURRENT_SOURCE_DIR}/an386.ld
            ${hdr} ${core_headers} VERBATIM)
  set(m4f_fw ${m4f_fw} ${elf} PARENT_SCOPE)
endfunction()
add_m4f_firmware(case_study ${cs_gains} embedded_case_study_diag_1_10)
add_m4f_firmware(iwp ${iwp_gains} embedded_iwp_1_20)
add_custom_target(adrc_pil_firmware_m4f ALL DEPENDS ${m4f_fw})
add_dependencies(adrc_pil_firmware_m4f adrc_embedded_gains)
add_dependencies(pil_harness adrc_pil_firmware_m4f)

add_test(NAME EmbeddedPilCortexM.CaseStudy
  COMMAND pil_harness case_study ${CMAKE_CURRENT_BINARY_DIR}/pil_m4f_case_study.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study.toml "diag(1,10)" 5)
add_test(NAME EmbeddedPilCortexM.Iwp
  COMMAND pil_harness iwp ${CMAKE_CURRENT_BINARY_DIR}/pil_m4f_iwp.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_iwp.toml "[1,20]" 5)
add_test(NAME EmbeddedPilCortexM.CaseStudyFaults
  COMMAND pil_harness case_study ${CMAKE_CURRENT_BINARY_DIR}/pil_m4f_case_study.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study.toml "diag(1,10)" 3 faults)
add_test(NAME EmbeddedPilCortexM.CaseStudyTransfer
  COMMAND pil_harness case_study ${CMAKE_CURRENT_BINARY_DIR}/pil_m4f_case_study.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study.toml "diag(1,10)" 3 transfer)
set_tests_properties(EmbeddedPilCortexM.CaseStudy EmbeddedPilCortexM.Iwp EmbeddedPilCortexM.CaseStudyFaults
  EmbeddedPilCortexM.CaseStudyTransfer PROPERTIES
  TIMEOUT 50 ENVIRONMENT ADRC_PIL_QEMU=${QEMU_SYSTEM_ARM})
