// A simulated ATmega328P (simavr) running one firmware image, with the two
// things the PIL harness and the cycle benchmark need: SRAM access to a named
// symbol, and the cycle count at each write of a marker register (GPIOR0).
// Host only; C++17.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_io.h>
}

namespace adrc::embedded {

class AvrChip {
 public:
  static constexpr std::uint16_t kGpior0 = 0x3E;  // GPIOR0, data-space address on the ATmega328P
  static constexpr std::uint32_t kSramOffset = 0x800000;  // the linker's data-space offset

  struct Mark {
    std::uint8_t value;
    std::uint64_t cycle;
  };

  AvrChip(const std::string& elf, std::uint32_t f_cpu = 16000000) {
    std::memset(&fw_, 0, sizeof fw_);
    if (elf_read_firmware(elf.c_str(), &fw_) != 0) throw std::runtime_error(elf + ": cannot read the ELF file");
    avr_ = avr_make_mcu_by_name("atmega328p");
    if (!avr_) throw std::runtime_error("simavr has no atmega328p");
    avr_init(avr_);
    avr_->frequency = f_cpu;
    avr_->log = 1;  // errors only
    avr_load_firmware(avr_, &fw_);
    avr_register_io_write(avr_, kGpior0, &AvrChip::on_marker, this);
  }
  AvrChip(const AvrChip&) = delete;
  AvrChip& operator=(const AvrChip&) = delete;
  ~AvrChip() {
    if (avr_) avr_terminate(avr_);
  }

  // SRAM address of a data symbol; throws if the ELF has none by that name.
  std::uint16_t symbol(const std::string& name) const {
    for (std::uint32_t i = 0; i < fw_.symbolcount; ++i)
      if (name == fw_.symbol[i]->symbol && fw_.symbol[i]->addr >= kSramOffset)
        return static_cast<std::uint16_t>(fw_.symbol[i]->addr - kSramOffset);
    throw std::runtime_error("firmware has no data symbol '" + name + "'");
  }

  template <typename T>
  T read(std::uint16_t addr) const {
    T v;
    std::memcpy(&v, avr_->data + addr, sizeof v);  // AVR and x86-64 are both little-endian IEEE 754
    return v;
  }
  template <typename T>
  void write(std::uint16_t addr, const T& v) {
    std::memcpy(avr_->data + addr, &v, sizeof v);
  }

  std::uint64_t cycle() const { return avr_->cycle; }

  // Runs until pred() holds, checking it after every instruction; throws if
  // the chip crashes, stops, or max_cycles pass.
  template <class Pred>
  void run_until(Pred pred, std::uint64_t max_cycles, const char* what) {
    const std::uint64_t start = avr_->cycle;
    while (!pred()) {
      const int state = avr_run(avr_);
      if (state == cpu_Done || state == cpu_Crashed)
        throw std::runtime_error(std::string("the AVR stopped (state ") + std::to_string(state) + ") while " + what);
      if (avr_->cycle - start > max_cycles)
        throw std::runtime_error(std::string("the AVR did not finish within ") + std::to_string(max_cycles) +
                                 " cycles while " + what);
    }
  }

  std::vector<Mark>& marks() { return marks_; }

 private:
  static void on_marker(avr_t* avr, avr_io_addr_t addr, std::uint8_t v, void* param) {
    avr->data[addr] = v;  // a write callback stores the value itself
    static_cast<AvrChip*>(param)->marks_.push_back({v, avr->cycle});
  }

  elf_firmware_t fw_;
  avr_t* avr_ = nullptr;
  std::vector<Mark> marks_;
};

}  // namespace adrc::embedded
