#include "ground/console/csv.hpp"

#include "base/error.hpp"

namespace ffsim::ground::console {

std::string csv_field(std::string_view value) {
  if (value.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(value);
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out_ << ',';
    out_ << csv_field(fields[i]);
  }
  out_ << eol_;
  ++rows_;
}

std::vector<std::vector<std::string>> parse_csv(std::string_view text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  std::size_t i = 0;
  std::size_t line = 1;
  bool field_started = false;  // anything (even an empty quoted field) seen in this record
  const auto end_field = [&] {
    record.push_back(std::move(field));
    field.clear();
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '"' && field.empty() && (i == 0 || text[i - 1] == ',' || text[i - 1] == '\n')) {
      ++i;  // quoted field
      for (;;) {
        if (i >= text.size()) throw InputError("csv: line " + std::to_string(line) + ": unterminated quote");
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        if (text[i] == '\n') ++line;
        field += text[i++];
      }
      field_started = true;
      if (i < text.size() && text[i] != ',' && text[i] != '\r' && text[i] != '\n') {
        throw InputError("csv: line " + std::to_string(line) + ": text after a closing quote");
      }
      continue;
    }
    if (c == ',') {
      end_field();
      field_started = true;
      ++i;
    } else if (c == '\r' || c == '\n') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      ++i;
      end_field();
      records.push_back(std::move(record));
      record.clear();
      field_started = false;
      ++line;
    } else {
      if (c == '"')
        throw InputError("csv: line " + std::to_string(line) + ": quote inside an unquoted field");
      field += c;
      field_started = true;
      ++i;
    }
  }
  if (field_started || !field.empty()) {
    end_field();
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace ffsim::ground::console
