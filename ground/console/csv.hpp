#pragma once
// RFC 4180 CSV: fields separated by commas, records ended by CRLF (LF on request); a field holding a comma,
// a double quote, CR or LF is enclosed in double quotes with each inner quote doubled; the first record is
// the header.
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace ffsim::ground::console {

// One field, quoted when RFC 4180 requires it.
std::string csv_field(std::string_view value);

class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out, bool crlf = true) : out_(out), eol_(crlf ? "\r\n" : "\n") {}
  void row(const std::vector<std::string>& fields);
  std::size_t rows() const { return rows_; }  // header included

 private:
  std::ostream& out_;
  const char* eol_;
  std::size_t rows_ = 0;
};

// Splits CSV text back into records (RFC 4180, CRLF or LF); used by the tests and by tools that read our
// exports. A quote inside an unquoted field or an unterminated quoted field throws InputError.
std::vector<std::vector<std::string>> parse_csv(std::string_view text);

}  // namespace ffsim::ground::console
