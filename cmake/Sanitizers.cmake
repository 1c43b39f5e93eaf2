# Sanitizer builds, selected by the cache variable BIPED_SANITIZE (see CMakePresets.json):
#   address  -> AddressSanitizer + UndefinedBehaviorSanitizer (no recovery: the first report aborts)
#   thread   -> ThreadSanitizer
#   ""       -> none (default)
# The flags are added globally (every target, including the tests) and BIPED_SANITIZER_BUILD is
# defined so code that cannot coexist with a sanitizer runtime (test/support/allocation_counter.cpp
# replaces malloc) can switch to the sanitizer's own hooks.
include_guard(GLOBAL)

set(BIPED_SANITIZE "" CACHE STRING "Sanitizer build: address (ASan+UBSan), thread (TSan) or empty")
set_property(CACHE BIPED_SANITIZE PROPERTY STRINGS "" address thread)

if(BIPED_SANITIZE STREQUAL "address")
  set(_biped_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
elseif(BIPED_SANITIZE STREQUAL "thread")
  set(_biped_sanitize_flags -fsanitize=thread -fno-omit-frame-pointer)
elseif(NOT BIPED_SANITIZE STREQUAL "")
  message(FATAL_ERROR "BIPED_SANITIZE must be 'address', 'thread' or empty, not '${BIPED_SANITIZE}'")
endif()

if(_biped_sanitize_flags)
  message(STATUS "Sanitizer build: ${BIPED_SANITIZE} (${_biped_sanitize_flags})")
  add_compile_options(${_biped_sanitize_flags})
  add_link_options(${_biped_sanitize_flags})
  add_compile_definitions(BIPED_SANITIZER_BUILD=1)
  if(BIPED_SANITIZE STREQUAL "thread")
    # GCC warns that TSan does not instrument std::atomic_thread_fence (used by the state mailbox's
    # sequence lock); with -Werror that stops the build. The fence is still correct; TSan just
    # cannot see it, so its effect is reported, not hidden, if it ever matters.
    add_compile_options(-Wno-tsan)
  endif()
endif()
