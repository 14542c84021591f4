#include "board.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

// Pins: motor PWM OC1A (PB5, D11) left, OC1B (PB6, D12) right; direction PA0 (D22) left, PA1 (D23) right;
// LEDs OC4A/B/C (PH3..PH5, D6..D8) red, green, blue; current sensors ADC0 (A0) left, ADC1 (A1) right;
// R/C channels 0..5 on the external interrupts INT0..INT5 (PD0..PD3 = D21..D18, PE4, PE5 = D2, D3; simavr
// raises no pin-change interrupts on port K); button PG5 (D4) to ground. UART0 (USB) to the laptop.
namespace board {
namespace {

volatile uint32_t g_millis = 0;
volatile uint8_t g_rx[256], g_rx_head = 0, g_rx_tail = 0;  // ring buffers: uint8_t indices wrap at 256
volatile uint8_t g_tx[256], g_tx_head = 0, g_tx_tail = 0;
volatile uint16_t g_rc_rise[firmware::kRcChannels], g_rc_width[firmware::kRcChannels];
volatile uint32_t g_rc_at[firmware::kRcChannels];

// ACS712-05B: 185 mV per A about Vcc / 2, read against AVcc (5 V) in 10 bits.
float amps(uint16_t adc) { return (static_cast<float>(adc) - 512.0f) * (5.0f / 1023.0f) / 0.185f; }

uint16_t readAdc(uint8_t channel) {
  ADMUX = static_cast<uint8_t>(_BV(REFS0) | (channel & 0x07));
  ADCSRA |= _BV(ADSC);
  while (ADCSRA & _BV(ADSC)) {
  }
  return ADC;
}

}  // namespace

ISR(TIMER0_COMPA_vect) { ++g_millis; }

ISR(USART0_RX_vect) {
  const uint8_t b = UDR0, next = static_cast<uint8_t>(g_rx_head + 1);
  if (next != g_rx_tail) g_rx[g_rx_head] = b, g_rx_head = next;  // full: the byte is lost (the parser resyncs)
}

ISR(USART0_UDRE_vect) {
  if (g_tx_tail == g_tx_head) {
    UCSR0B &= static_cast<uint8_t>(~_BV(UDRIE0));
    return;
  }
  UDR0 = g_tx[g_tx_tail];
  g_tx_tail = static_cast<uint8_t>(g_tx_tail + 1);
}

// R/C pulses: the width of each high pulse, timed by Timer5 at 0.5 us per tick; INTn fires on both edges.
inline void rcEdge(uint8_t ch, bool high) {
  const uint16_t now = TCNT5;
  if (high) g_rc_rise[ch] = now;
  else g_rc_width[ch] = static_cast<uint16_t>((now - g_rc_rise[ch]) / 2), g_rc_at[ch] = g_millis;
}
ISR(INT0_vect) { rcEdge(0, PIND & _BV(PD0)); }
ISR(INT1_vect) { rcEdge(1, PIND & _BV(PD1)); }
ISR(INT2_vect) { rcEdge(2, PIND & _BV(PD2)); }
ISR(INT3_vect) { rcEdge(3, PIND & _BV(PD3)); }
ISR(INT4_vect) { rcEdge(4, PINE & _BV(PE4)); }
ISR(INT5_vect) { rcEdge(5, PINE & _BV(PE5)); }

void init() {
  // millis: Timer0 CTC, 16 MHz / 64 / 250 = 1 kHz
  TCCR0A = _BV(WGM01), TCCR0B = _BV(CS01) | _BV(CS00), OCR0A = 249, TIMSK0 = _BV(OCIE0A);
  // UART0: U2X first, then the baud register (simavr ignores U2X set after it)
  UCSR0A = _BV(U2X0);
  UBRR0 = static_cast<uint16_t>((F_CPU + 4UL * BAUD) / (8UL * BAUD) - 1UL);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
  // motors: Timer1 fast PWM 8 bit on OC1A/OC1B, 16 MHz / 64 / 256 = 977 Hz; direction pins
  DDRB |= _BV(PB5) | _BV(PB6), DDRA |= _BV(PA0) | _BV(PA1);
  TCCR1A = _BV(COM1A1) | _BV(COM1B1) | _BV(WGM10), TCCR1B = _BV(WGM12) | _BV(CS11) | _BV(CS10);
  OCR1A = 0, OCR1B = 0;
  // LEDs: Timer4 fast PWM 8 bit on OC4A..C
  DDRH |= _BV(PH3) | _BV(PH4) | _BV(PH5);
  TCCR4A = _BV(COM4A1) | _BV(COM4B1) | _BV(COM4C1) | _BV(WGM40), TCCR4B = _BV(WGM42) | _BV(CS41) | _BV(CS40);
  // ADC: AVcc reference, 16 MHz / 128 = 125 kHz
  ADCSRA = _BV(ADEN) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0);
  // R/C: Timer5 free running at 2 MHz; INT0..INT5 on any edge
  TCCR5A = 0, TCCR5B = _BV(CS51);
  DDRD &= static_cast<uint8_t>(~0x0F), DDRE &= static_cast<uint8_t>(~(_BV(PE4) | _BV(PE5)));
  EICRA = _BV(ISC00) | _BV(ISC10) | _BV(ISC20) | _BV(ISC30), EICRB = _BV(ISC40) | _BV(ISC50);
  EIMSK = 0x3F;
  // button: input with pull-up
  DDRG &= static_cast<uint8_t>(~_BV(PG5)), PORTG |= _BV(PG5);
}

uint32_t millis() {
  uint32_t t;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { t = g_millis; }
  return t;
}

bool uartAvailable() { return g_rx_head != g_rx_tail; }

uint8_t uartRead() {
  const uint8_t b = g_rx[g_rx_tail];
  g_rx_tail = static_cast<uint8_t>(g_rx_tail + 1);
  return b;
}

void uartWrite(const uint8_t* data, uint16_t n) {
  for (uint16_t i = 0; i < n; ++i) {
    const uint8_t next = static_cast<uint8_t>(g_tx_head + 1);
    while (next == g_tx_tail) {  // full: wait for the transmitter
    }
    g_tx[g_tx_head] = data[i];
    g_tx_head = next;
    UCSR0B |= _BV(UDRIE0);
  }
}

firmware::Inputs readInputs() {
  firmware::Inputs in;
  in.current_amps[firmware::kLeft] = amps(readAdc(0));
  in.current_amps[firmware::kRight] = amps(readAdc(1));
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {  // the clock with the pulses, never before them: no edge can come after now
    for (uint8_t ch = 0; ch < firmware::kRcChannels; ++ch) in.rc_us[ch] = g_rc_width[ch], in.rc_at_ms[ch] = g_rc_at[ch];
    in.now_ms = g_millis;
  }
  in.button_down = !(PING & _BV(PG5));
  return in;
}

void apply(const firmware::Outputs& out) {
  const int16_t l = out.duty[firmware::kLeft], r = out.duty[firmware::kRight];
  OCR1A = static_cast<uint8_t>(l < 0 ? -l : l), OCR1B = static_cast<uint8_t>(r < 0 ? -r : r);
  if (l < 0) PORTA |= _BV(PA0);
  else PORTA &= static_cast<uint8_t>(~_BV(PA0));
  if (r < 0) PORTA |= _BV(PA1);
  else PORTA &= static_cast<uint8_t>(~_BV(PA1));
  OCR4A = out.led[0], OCR4B = out.led[1], OCR4C = out.led[2];
}

}  // namespace board
