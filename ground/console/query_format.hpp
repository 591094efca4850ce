#pragma once
// Printing an archive query result (ground::QueryResult, from Archive::query): an aligned text table for
// people, or one JSON document for `--json` (STYLE §8).
//
// Table: a header row, a dashes row, then the rows; columns as wide as their widest cell (counted in UTF-8
// code points), numbers right-aligned, text left-aligned; control characters in a cell are shown escaped
// (\n, \t, \r) and cells longer than max_cell_width are cut with "..."; a last line says how many rows and
// whether the limit cut the result.
//
// JSON: {"columns": [...], "rows": [[...], ...], "row_count": N, "truncated": bool}. Rows are arrays (a
// query may repeat a column name). Archive::query returns text cells, so a cell that reads as a whole
// number becomes a JSON integer, one that reads as a decimal number a JSON number, "NULL" null, anything
// else a string: a TEXT value spelled like a number or "NULL" comes out as one.
#include <cstddef>
#include <string>

#include "ground/archive/archive.hpp"

namespace ffsim::ground::console {

struct TableFormat {
  std::size_t max_cell_width = 60;  // 0: no limit
  bool footer = true;               // "(N rows)" / "(first N rows; more not shown: raise --limit)"
};

std::string format_table(const QueryResult& result, const TableFormat& format = {});
std::string format_json(const QueryResult& result);  // compact, one line, ends with '\n'

}  // namespace ffsim::ground::console
