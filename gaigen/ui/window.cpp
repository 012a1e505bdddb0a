#include "window.hpp"

#include <FL/Fl.H>
#include <FL/Fl_File_Chooser.H>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <sstream>

namespace gaigen::ui {

namespace {

// The editor's styles: plain text, and the line of the error.
Fl_Text_Display::Style_Table_Entry kStyles[] = {
    {FL_BLACK, FL_COURIER, 13, 0},
    {FL_RED, FL_COURIER_BOLD, 13, 0},
};

template <void (GaigenWindow::*action)()>
void call(Fl_Widget*, void* w) {
  (static_cast<GaigenWindow*>(w)->*action)();
}

void modified_cb(int, int inserted, int deleted, int, const char*, void* w) {
  if (inserted || deleted) static_cast<GaigenWindow*>(w)->text_changed();
}

void open_cb(Fl_Widget*, void* w) {
  if (const char* f = fl_file_chooser("Open a spec", "*.gaspec", nullptr)) static_cast<GaigenWindow*>(w)->open(f);
}
void save_as_cb(Fl_Widget*, void* w) {
  auto* win = static_cast<GaigenWindow*>(w);
  if (const char* f = fl_file_chooser("Save the spec as", "*.gaspec", win->document().file().c_str())) win->save_as(f);
}
void new_cb(Fl_Widget*, void* w) { static_cast<GaigenWindow*>(w)->new_spec(); }
void quit_cb(Fl_Widget*, void* w) { static_cast<GaigenWindow*>(w)->hide(); }
void choose_dir_cb(Fl_Widget*, void* w) {
  auto* win = static_cast<GaigenWindow*>(w);
  if (const char* d = fl_dir_chooser("Generate into", win->out_dir_->value())) win->out_dir_->value(d);
}

Fl_Input* field(int x, int y, int w, const char* label, const char* tip) {
  auto* in = new Fl_Input(x, y, w, 24, label);
  in->tooltip(tip);
  return in;
}

}  // namespace

GaigenWindow::GaigenWindow(int w, int h) : Fl_Double_Window(w, h, "gaigen-ui") {
  menu_ = new Fl_Menu_Bar(0, 0, w, 25);
  menu_->add("&File/&New spec", FL_CTRL + 'n', new_cb, this);
  menu_->add("&File/&Open spec...", FL_CTRL + 'o', open_cb, this);
  menu_->add("&File/&Save spec", FL_CTRL + 's', call<&GaigenWindow::save>, this);
  menu_->add("&File/Save spec &as...", FL_CTRL + FL_SHIFT + 's', save_as_cb, this);
  menu_->add("&File/&Quit", FL_CTRL + 'q', quit_cb, this);

  // The spec's text, and its error.
  text_ = new Fl_Text_Buffer();
  style_ = new Fl_Text_Buffer();
  editor_ = new Fl_Text_Editor(5, 30, 560, 520);
  editor_->buffer(text_);
  editor_->highlight_data(style_, kStyles, int(sizeof kStyles / sizeof kStyles[0]), 'A', nullptr, nullptr);
  editor_->textfont(FL_COURIER);
  error_ = new Fl_Box(5, 552, 560, 40);
  error_->align(FL_ALIGN_LEFT | FL_ALIGN_TOP | FL_ALIGN_INSIDE | FL_ALIGN_WRAP);
  error_->labelcolor(FL_RED);

  // The algebra, as parsed.
  int x = 575, fw = w - x - 5;
  basis_ = new Fl_Box(x, 30, fw, 22);
  basis_->align(FL_ALIGN_LEFT | FL_ALIGN_INSIDE);
  metric_ = new Fl_Browser(x, 72, fw, 70, "metric");
  metric_->align(FL_ALIGN_TOP_LEFT);
  metric_a_ = field(x + 20, 145, 70, "A", "a basis vector");
  metric_b_ = field(x + 110, 145, 70, "B", "a basis vector");
  metric_value_ = field(x + 230, 145, 70, "value", "an exact rational: 1, -1, 1/2");
  set_metric_ = new Fl_Button(x + 310, 145, 100, 24, "Set metric");
  set_metric_->callback(call<&GaigenWindow::set_metric_entry>, this);

  types_ = new Fl_Hold_Browser(x, 190, fw, 110, "types");
  types_->align(FL_ALIGN_TOP_LEFT);
  type_name_ = field(x + 40, 303, 90, "name", "the new type's name");
  type_blades_ = field(x + 180, 303, 150, "blades", "e1 e2 e1^e2 (and 'where e1 = 1')");
  add_type_ = new Fl_Button(x + 335, 303, 80, 24, "Add type");
  add_type_->callback(call<&GaigenWindow::add_type>, this);
  remove_type_ = new Fl_Button(x + 420, 303, 90, 24, "Remove type");
  remove_type_->callback(call<&GaigenWindow::remove_selected_type>, this);

  functions_ = new Fl_Hold_Browser(x, 348, fw, 130, "functions");
  functions_->align(FL_ALIGN_TOP_LEFT);
  function_words_ = field(x + 50, 481, 200, "function", "KIND TYPE [TYPE] [GRADE]: gp vector bivector");
  add_function_ = new Fl_Button(x + 255, 481, 105, 24, "Add function");
  add_function_->callback(call<&GaigenWindow::add_function>, this);
  remove_function_ = new Fl_Button(x + 365, 481, 125, 24, "Remove function");
  remove_function_->callback(call<&GaigenWindow::remove_selected_function>, this);

  out_dir_ = field(x + 50, 515, 250, "out", "the folder the code is written to");
  auto* choose = new Fl_Button(x + 305, 515, 30, 24, "...");
  choose->callback(choose_dir_cb, this);
  generate_ = new Fl_Button(x + 340, 515, 100, 24, "Generate");
  generate_->callback(call<&GaigenWindow::generate>, this);

  profile_path_ = field(x + 50, 545, 250, "profile", "a profile (docs/profile-format.md); empty: choose one");
  load_profile_ = new Fl_Button(x + 305, 545, 105, 24, "Load profile");
  load_profile_->callback(call<&GaigenWindow::load_profile>, this);
  report_ = new Fl_Browser(x, 575, fw, 120);
  remove_unused_ = new Fl_Check_Button(x, 698, 200, 24, "also remove unused");
  apply_profile_ = new Fl_Button(x + 210, 698, 120, 24, "Apply profile");
  apply_profile_->callback(call<&GaigenWindow::apply_loaded_profile>, this);
  apply_profile_->deactivate();

  log_buffer_ = new Fl_Text_Buffer();
  log_ = new Fl_Text_Display(5, 598, 560, h - 603);
  log_->buffer(log_buffer_);
  log_->textfont(FL_COURIER);
  log_->textsize(11);
  end();
  resizable(editor_);
  text_->add_modify_callback(modified_cb, this);
  show_document(true);
  log("New spec. Open one with File > Open.");
}

GaigenWindow::~GaigenWindow() {
  text_->remove_modify_callback(modified_cb, this);
  editor_->buffer(nullptr);
  log_->buffer(nullptr);
  delete text_;
  delete style_;
  delete log_buffer_;
}

bool GaigenWindow::open(const std::string& path) {
  try {
    doc_ = SpecDocument::load(path);
  } catch (const std::exception& e) {
    log(e.what());
    return false;
  }
  report_data_.reset();
  report_->clear();
  apply_profile_->deactivate();
  copy_label(("gaigen-ui: " + path).c_str());
  show_document(true);
  log("Opened " + path + ".");
  return true;
}

void GaigenWindow::new_spec() {
  doc_ = SpecDocument();
  copy_label("gaigen-ui: untitled.gaspec");
  show_document(true);
}

std::string GaigenWindow::editor_text() const {
  char* t = text_->text();
  std::string s = t;
  std::free(t);
  return s;
}

void GaigenWindow::set_editor_text(const std::string& text) { text_->text(text.c_str()); }

void GaigenWindow::save() { save_as(doc_.file()); }

void GaigenWindow::save_as(const std::string& path) {
  try {
    doc_.save(path);
    copy_label(("gaigen-ui: " + path).c_str());
    log("Saved " + path + ".");
  } catch (const std::exception& e) {
    log(e.what());
  }
}

void GaigenWindow::text_changed() {
  if (updating_) return;
  doc_.set_text(editor_text());
  show_document(false);
}

void GaigenWindow::show_document(bool replace_text) {
  updating_ = true;
  if (replace_text && editor_text() != doc_.text()) text_->text(doc_.text().c_str());
  updating_ = false;
  // The error's line in the error style, the rest plain.
  std::string styles(std::size_t(text_->length()), 'A');
  const auto& err = doc_.error();
  if (err && err->line > 0) {
    int start = text_->skip_lines(0, err->line - 1), end = text_->line_end(start);
    std::fill(styles.begin() + start, styles.begin() + std::max(start, end), 'B');
    text_->highlight(start, end + 1);  // and the line's background
  } else {
    text_->unhighlight();
  }
  style_->text(styles.c_str());
  editor_->redraw();
  if (err) {
    error_label_ = err->message;
    if (err->line > 0 && replace_text) {  // not while the user types
      editor_->insert_position(std::min(text_->length(), text_->skip_lines(0, err->line - 1) + err->column - 1));
      editor_->show_insert_position();
    }
  } else {
    error_label_.clear();
  }
  error_->copy_label(error_label_.c_str());
  if (!doc_.ok()) return;  // the lists keep the last good parse
  const Spec& s = doc_.spec();
  basis_label_ = "algebra " + s.name + ", basis:";
  for (const auto& b : s.basis) basis_label_ += " " + b;
  basis_->copy_label(basis_label_.c_str());
  metric_->clear();
  for (size_t a = 0; a < s.basis.size(); ++a)
    for (size_t b = a; b < s.basis.size(); ++b)
      if (!s.metric[a][b].is_zero())
        metric_->add((s.basis[a] + "." + s.basis[b] + " = " + s.metric[a][b].to_string()).c_str());
  types_->clear();
  type_lines_.clear();
  for (const auto& t : s.types) {
    std::string line = doc_.line(t.where.line);
    types_->add(line.c_str());
    type_lines_.push_back(t.where.line);
  }
  functions_->clear();
  function_lines_.clear();
  for (const auto& f : s.functions) {
    functions_->add(function_words(f).c_str());
    function_lines_.push_back(f.where.line);
  }
}

int GaigenWindow::highlighted_line() const {
  char* s = style_->text();
  std::string styles = s;
  std::free(s);
  auto at = styles.find('B');
  if (at == std::string::npos) return 0;
  return text_->count_lines(0, int(at)) + 1;
}

void GaigenWindow::log(const std::string& text) {
  log_buffer_->text(text.c_str());
  log_->scroll(0, 0);
}

std::string GaigenWindow::log_text() const {
  char* t = log_buffer_->text();
  std::string s = t;
  std::free(t);
  return s;
}

void GaigenWindow::generate() {
  std::string dir = out_dir_->value();
  if (dir.empty()) {
    log("Generate: choose the folder to write the code to (the 'out' field).");
    return;
  }
  try {
    Generated g = doc_.generate();
    write_generated(g, dir);
    std::string text = "Generated into " + dir + ":";
    for (const auto& [name, code] : g.files) text += " " + name;
    log(text + "\n" + g.summary);
  } catch (const SpecError& e) {
    log(std::string("Generate failed:\n") + e.what());
  } catch (const std::exception& e) {
    log("Generate failed: " + dir + ": " + e.what());
  }
}

void GaigenWindow::load_profile() {
  std::string path = profile_path_->value();
  if (path.empty()) {
    const char* f = fl_file_chooser("Load a profile", "*.profile", nullptr);
    if (!f) return;
    path = f;
    profile_path_->value(f);
  }
  report_->clear();
  report_data_.reset();
  apply_profile_->deactivate();
  if (!doc_.ok()) {
    log("Load profile: the spec has an error; fix it first:\n" + doc_.error()->message);
    return;
  }
  try {
    ProfileReport r = read_profile(doc_, path);
    report_->add(("@B" + std::to_string(FL_DARK_BLUE) + "@.missing specializations (fallbacks):").c_str());
    for (const auto& f : r.fallbacks)
      report_->add(
          ("@." + std::to_string(f.count) + " calls  " + f.float_type + "  " + f.id + "  " + f.function).c_str());
    report_->add(("@B" + std::to_string(FL_DARK_BLUE) + "@.Apply adds:").c_str());
    for (const auto& t : r.types_to_add) report_->add(("@.  " + t).c_str());
    for (const auto& f : r.to_add) report_->add(("@.  function " + f).c_str());
    report_->add(("@B" + std::to_string(FL_DARK_BLUE) + "@.unused functions (never called):").c_str());
    for (const auto& u : r.unused) report_->add(("@.  " + u).c_str());
    log("Read " + path + ": " + std::to_string(r.fallbacks.size()) + " fallbacks, " + std::to_string(r.to_add.size()) +
        " functions to add, " + std::to_string(r.unused.size()) + " unused.");
    report_data_ = std::move(r);
    apply_profile_->activate();
  } catch (const SpecError& e) {
    log(std::string("Load profile failed:\n") + e.what());
  }
}

void GaigenWindow::apply_loaded_profile() {
  if (!report_data_) return;
  apply_profile(doc_, *report_data_, remove_unused_->value() != 0);
  report_data_.reset();
  apply_profile_->deactivate();
  show_document(true);
  log(doc_.ok() ? "Applied the profile to the spec."
                : "Applied the profile; the spec now has an error:\n" + doc_.error()->message);
}

void GaigenWindow::add_type() {
  if (!*type_name_->value() || !*type_blades_->value()) {
    log("Add type: give its name and its blades.");
    return;
  }
  doc_.add_type(type_name_->value(), type_blades_->value());
  show_document(true);
}

void GaigenWindow::remove_selected_type() {
  const int line = types_->value();  // 1-based; 0: none selected
  if (line < 1 || line > int(type_lines_.size())) return log("Remove type: select a type first.");
  doc_.remove_line(type_lines_[size_t(line - 1)]);
  show_document(true);
}

void GaigenWindow::add_function() {
  if (!*function_words_->value()) return log("Add function: give KIND TYPE [TYPE] [GRADE], e.g. gp vector bivector.");
  doc_.add_function(function_words_->value());
  show_document(true);
}

void GaigenWindow::remove_selected_function() {
  const int line = functions_->value();  // 1-based; 0: none selected
  if (line < 1 || line > int(function_lines_.size())) return log("Remove function: select a function first.");
  doc_.remove_line(function_lines_[size_t(line - 1)]);
  show_document(true);
}

void GaigenWindow::set_metric_entry() {
  if (!*metric_a_->value() || !*metric_b_->value() || !*metric_value_->value())
    return log("Set metric: give A, B and the value.");
  doc_.set_metric(metric_a_->value(), metric_b_->value(), metric_value_->value());
  show_document(true);
}

}  // namespace gaigen::ui
