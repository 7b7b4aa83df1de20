# A wind table file is checked the same way, at its own line and column.
world:
  wind:
    table_W_m_s: {file: wind_table_times.csv}
