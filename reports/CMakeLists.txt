# pb_reports
