#include "report_data.hpp"
#include "report_folder.hpp"
#include "statistics.hpp"

#include <ink/tools/image_file.hpp>

namespace ink::capture {

// Writes every report file into the folder's temporary place and moves them into DIR.
Result<void> write_report(ReportFolder& folder, const CaptureResult& result) {
    const std::vector<StyleStats> stats = compute_stats(result);
    std::vector<std::string> files;
    std::vector<std::string> pngs;
    for (std::size_t i = 0; i < result.styles.size(); ++i) {
        const std::string name = screenshot_name(result.styles[i]);
        INK_TRY(tools::write_image_file(folder.temp() / name, result.screenshots[i]));
        pngs.push_back(read_file_bytes(folder.temp() / name));
        files.push_back(name);
    }
    INK_TRY(tools::write_image_file(folder.temp() / "contact-sheet.png",
                                    contact_sheet(result.screenshots, result.styles)));
    files.emplace_back("contact-sheet.png");
    INK_TRY(folder.write("report.csv", report_csv(result)));
    files.emplace_back("report.csv");
    INK_TRY(folder.write("report.html", report_html(result, stats, pngs)));
    files.emplace_back("report.html");
    INK_TRY(folder.write("report.json", report_json(result, stats).dump(2) + "\n"));
    files.emplace_back("report.json");
    return folder.commit(files);
}

} // namespace ink::capture
